# The radio bridge's core: Commands to CRTP packets (legacy RPYT through the measured thrust curve, stop,
# emergency stop), mocap poses to external-pose packets, the command watchdog and the link status.
# Pure: it returns packets and never touches a link or a clock.
add_library(pogo_radio_bridge_core src/legacy_thrust.cpp src/params.cpp src/link_summary.cpp src/radio_bridge.cpp src/pose_broadcast.cpp src/command_schedule.cpp src/log_clock.cpp
  src/telemetry_client.cpp)
target_include_directories(pogo_radio_bridge_core PUBLIC include)
# Only pogo::link::LinkStats (plain data) is used: its header, not the library that drives radios.
target_include_directories(pogo_radio_bridge_core PUBLIC $<TARGET_PROPERTY:pogo_link,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(pogo_radio_bridge_core PUBLIC pogo_crazyflie pogo_crtp pogo_graph_types pogo_config)

add_executable(pogo_radio_bridge_core_tests
  test/test_legacy_thrust.cpp
  test/test_params.cpp
  test/test_radio_bridge.cpp
  test/test_pose_and_status.cpp
  test/test_pose_broadcast.cpp
  test/test_command_schedule.cpp
  test/test_log_clock.cpp
  test/test_command_owner.cpp
  test/test_stale_descent.cpp
  test/test_telemetry_client.cpp)
# The telemetry client is tested against the emulated Crazyflie's log and param servers (test-only dependency).
target_link_libraries(pogo_radio_bridge_core_tests PRIVATE pogo_radio_bridge_core pogo_emulator_core GTest::gtest_main)
target_compile_definitions(pogo_radio_bridge_core_tests PRIVATE POGO_DEPLOY_DIR="${CMAKE_SOURCE_DIR}/deploy")
gtest_discover_tests(pogo_radio_bridge_core_tests DISCOVERY_TIMEOUT 60)
