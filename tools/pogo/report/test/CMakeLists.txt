add_executable(pogo_report_tests
  test_flight_summary.cpp
  test_fleet_summary.cpp
  test_flight_report.cpp
  test_telemetry_energy.cpp
  test_landing_meter.cpp)
# The telemetry energy is checked against the emulated vehicle's truth (test-only dependency).
target_link_libraries(pogo_report_tests PRIVATE pogo_report pogo_emulator_core GTest::gtest_main)
target_compile_definitions(pogo_report_tests PRIVATE POGO_DEPLOY_DIR="${CMAKE_SOURCE_DIR}/deploy")
gtest_discover_tests(pogo_report_tests DISCOVERY_TIMEOUT 60)

# The CLI tests run the real `pogo report` on recordings they write with the MCAP writer.
add_executable(pogo_report_cli_tests test_report_cli.cpp)
target_link_libraries(pogo_report_cli_tests PRIVATE pogo_report pogo_mcap pogo_service pogo_test_support GTest::gtest_main)
target_compile_definitions(pogo_report_cli_tests PRIVATE POGO_BIN="$<TARGET_FILE:pogo>")
add_dependencies(pogo_report_cli_tests pogo)
gtest_discover_tests(pogo_report_cli_tests DISCOVERY_TIMEOUT 60)
