add_executable(pogo-estimator main.cpp)
target_link_libraries(pogo-estimator PRIVATE pogo_service pogo_estimation)
install(TARGETS pogo-estimator RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
