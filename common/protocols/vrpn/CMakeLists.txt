add_library(pogo_vrpn src/wire.cpp src/framer.cpp src/connection.cpp src/tracker_client.cpp src/tracker_server.cpp)
target_include_directories(pogo_vrpn PUBLIC include)
target_link_libraries(pogo_vrpn PUBLIC pogo_protocols_core)

# The libFuzzer entry point in fuzz/ is built by the fuzz configuration, not here.
add_executable(pogo_vrpn_tests test/test_wire.cpp test/test_framer.cpp test/test_session.cpp)
target_link_libraries(pogo_vrpn_tests PRIVATE pogo_vrpn GTest::gtest_main Threads::Threads)
pogo_add_network_test(pogo_vrpn_tests)
