# The plant emulator's core: emulated Crazyflie firmware, the vehicle simulation and the emulated
# mocap. Pure like every core: no DDS, no clock reads; the service main wraps it.
add_library(pogo_emulator_core
  src/motor_thrust.cpp
  src/power_distribution.cpp
  src/attitude_controller.cpp
  src/commander.cpp
  src/supervisor.cpp
  src/battery.cpp
  src/onboard_log.cpp
  src/onboard_params.cpp
  src/firmware_description.cpp
  src/firmware_toc.cpp
  src/onboard_memory.cpp
  src/accelerometer.cpp
  src/crazyflie.cpp
  src/vehicle_sim.cpp
  src/mocap.cpp
  src/emulator_params.cpp)
target_include_directories(pogo_emulator_core PUBLIC include)
target_link_libraries(pogo_emulator_core PUBLIC pogo_crazyflie
  pogo_model pogo_control pogo_sim pogo_config pogo_crtp pogo_natnet pogo_graph_types Eigen3::Eigen yaml-cpp)

add_executable(pogo_emulator_core_tests
  test/test_thrust_and_motors.cpp
  test/test_commander.cpp
  test/test_supervisor.cpp
  test/test_crazyflie.cpp
  test/test_accelerometer.cpp
  test/test_battery.cpp
  test/test_onboard_telemetry.cpp
  test/test_vehicle_sim.cpp
  test/test_mocap.cpp
  test/test_emulator_params.cpp)
target_link_libraries(pogo_emulator_core_tests PRIVATE pogo_emulator_core GTest::gtest_main)
target_compile_definitions(pogo_emulator_core_tests PRIVATE POGO_DEPLOY_DIR="${CMAKE_SOURCE_DIR}/deploy")
gtest_discover_tests(pogo_emulator_core_tests DISCOVERY_TIMEOUT 60)
