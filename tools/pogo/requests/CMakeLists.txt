# The asking side of acknowledged requests (goals, emulator controls, params), for the tools and the benchmarks: it
# knows the replies' IDL, not the services that give them.
add_library(pogo_request_client STATIC src/request_client.cpp)
target_include_directories(pogo_request_client PUBLIC include)
target_link_libraries(pogo_request_client PUBLIC pogo_service)

add_executable(pogo_request_client_tests test/test_request_ids.cpp)
target_link_libraries(pogo_request_client_tests PRIVATE pogo_request_client GTest::gtest_main Threads::Threads)
gtest_discover_tests(pogo_request_client_tests DISCOVERY_TIMEOUT 60)
