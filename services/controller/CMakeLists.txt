add_executable(pogo-controller main.cpp)
target_link_libraries(pogo-controller PRIVATE pogo_service pogo_flight_control)
