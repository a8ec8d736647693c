# The recorder's core: serialized samples to MCAP files (no DDS, no clock).
add_library(pogo_recorder src/params.cpp src/topic_filter.cpp src/recording.cpp)
target_include_directories(pogo_recorder PUBLIC include)
target_link_libraries(pogo_recorder PUBLIC pogo_mcap pogo_config pogo_graph_types)

add_executable(pogo_recorder_tests test/test_recording.cpp)
target_link_libraries(pogo_recorder_tests PRIVATE pogo_recorder pogo_test_support GTest::gtest_main)
gtest_discover_tests(pogo_recorder_tests DISCOVERY_TIMEOUT 60)
