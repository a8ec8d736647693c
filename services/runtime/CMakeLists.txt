find_package(spdlog REQUIRED)
add_library(pogo_service src/service.cpp src/wake_loop.cpp src/hop_trace.cpp src/replies.cpp src/clock_offsets.cpp src/clock_sync.cpp src/log_forwarder.cpp)
target_include_directories(pogo_service PUBLIC include)
target_link_libraries(pogo_service PUBLIC pogo_dds pogo_msgs_convert pogo_schemas pogo_graph_types pogo_config pogo_protocols_core CLI11::CLI11 spdlog::spdlog)

add_executable(pogo_service_tests test/test_hop_trace.cpp test/test_request_ledger.cpp test/test_clock_offsets.cpp test/test_log_queue.cpp)
target_link_libraries(pogo_service_tests PRIVATE pogo_service GTest::gtest_main)
gtest_discover_tests(pogo_service_tests DISCOVERY_TIMEOUT 60)
