# pogo_flight: one vehicle flown through a running graph by the tools (pogo mission, pogo experiment). The feed is
# pure (truth or state + telemetry into the report's samples, tested alone); the session speaks DDS.
add_library(pogo_flight STATIC src/vehicle_feed.cpp src/flight_session.cpp src/session_inputs.cpp src/fleet_inputs.cpp src/fleet_vehicles.cpp src/summary_json.cpp src/vehicle_params.cpp src/stall_watch.cpp)
target_include_directories(pogo_flight PUBLIC include)
target_link_libraries(pogo_flight PUBLIC pogo_report pogo_request_client pogo_msgs_convert pogo_sim pogo_controller_core CLI11::CLI11 nlohmann_json::nlohmann_json)

add_executable(pogo_flight_tests test/test_vehicle_feed.cpp test/test_stall_watch.cpp)
target_link_libraries(pogo_flight_tests PRIVATE pogo_flight GTest::gtest_main)
gtest_discover_tests(pogo_flight_tests DISCOVERY_TIMEOUT 60)
