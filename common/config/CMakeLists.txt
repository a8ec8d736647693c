add_library(pogo_config src/param_file.cpp src/install_paths.cpp src/graph_identity.cpp)
target_include_directories(pogo_config PUBLIC include)
target_link_libraries(pogo_config PUBLIC Eigen3::Eigen yaml-cpp)

add_executable(pogo_config_tests test/test_section.cpp test/test_graph_identity.cpp)
target_link_libraries(pogo_config_tests PRIVATE pogo_config GTest::gtest_main)
gtest_discover_tests(pogo_config_tests DISCOVERY_TIMEOUT 60)
