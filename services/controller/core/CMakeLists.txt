# The off-board controller's core: Bounce-Hover Controller over the geometric position law, ending in
# legacy roll/pitch/yaw-rate/thrust commands. Pure: no DDS, no clock.
add_library(pogo_controller_core src/params.cpp src/battery_guard.cpp src/vehicle_condition.cpp src/attitude_setpoint.cpp src/flight_controller.cpp src/touchdown.cpp src/landing.cpp)
target_include_directories(pogo_controller_core PUBLIC include)
target_link_libraries(pogo_controller_core PUBLIC pogo_control pogo_crazyflie pogo_graph_types pogo_config Eigen3::Eigen)

add_executable(pogo_controller_core_tests
  test/test_params.cpp
  test/test_flight_controller.cpp
  test/test_safety.cpp
  test/test_goals_and_regimes.cpp
  test/test_bounce_closed_loop.cpp
  test/test_touchdown.cpp
  test/test_safe_descent.cpp
  test/test_battery.cpp
  test/test_takeoff.cpp
  test/test_clock.cpp
  test/test_landing.cpp)
# The emulated accelerometer (test only) reads the plant as the firmware's filtered acc.z.
target_link_libraries(pogo_controller_core_tests PRIVATE pogo_controller_core pogo_sim pogo_emulator_core GTest::gtest_main)
target_compile_definitions(pogo_controller_core_tests PRIVATE POGO_DEPLOY_DIR="${CMAKE_SOURCE_DIR}/deploy")
gtest_discover_tests(pogo_controller_core_tests DISCOVERY_TIMEOUT 60)
