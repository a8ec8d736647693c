# The DDS layer: participants from the XML profiles, typed and raw endpoints, the WaitSet trigger.
add_library(pogo_dds src/participant.cpp src/trigger.cpp src/raw_reader.cpp)
target_include_directories(pogo_dds PUBLIC include)
target_link_libraries(pogo_dds PUBLIC pogo_msgs fastrtps fastcdr Threads::Threads)
target_compile_definitions(pogo_dds PRIVATE POGO_DEFAULT_DDS_PROFILES="${CMAKE_SOURCE_DIR}/deploy/dds/profiles.xml")

add_executable(pogo_dds_tests test/test_dds.cpp)
target_link_libraries(pogo_dds_tests PRIVATE pogo_dds GTest::gtest_main)
pogo_add_network_test(pogo_dds_tests)
