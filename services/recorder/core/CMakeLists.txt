# The recorder's core: serialized samples to MCAP files (no DDS, no clock).
add_library(pogo_recorder_core src/params.cpp src/topic_filter.cpp src/recording.cpp)
target_include_directories(pogo_recorder_core PUBLIC include)
target_link_libraries(pogo_recorder_core PUBLIC pogo_mcap pogo_config pogo_graph_types)

add_executable(pogo_recorder_core_tests test/test_recording.cpp)
target_link_libraries(pogo_recorder_core_tests PRIVATE pogo_recorder_core pogo_test_support GTest::gtest_main)
gtest_discover_tests(pogo_recorder_core_tests DISCOVERY_TIMEOUT 60)
