# What the 3-D view draws of the graph (Foxglove's frame transforms and scene from the vehicles' states and goals):
# shared by the live view and the recorder. Pure: no DDS, no clock.
add_library(pogo_view src/scene.cpp src/view_params.cpp)
target_include_directories(pogo_view PUBLIC include)
target_link_libraries(pogo_view PUBLIC pogo_foxglove_msg pogo_graph_types pogo_config)

add_executable(pogo_view_tests test/test_scene.cpp test/test_cdr_writer.cpp)
target_link_libraries(pogo_view_tests PRIVATE pogo_view GTest::gtest_main)
gtest_discover_tests(pogo_view_tests DISCOVERY_TIMEOUT 60)
