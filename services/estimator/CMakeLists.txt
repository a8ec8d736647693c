add_executable(pogo-estimator main.cpp)
target_link_libraries(pogo-estimator PRIVATE pogo_service pogo_estimation)
