# Deterministic re-simulation of recorded runs through the estimator and controller cores (pure).
add_library(pogo_replay src/comparison.cpp src/replay.cpp)
target_include_directories(pogo_replay PUBLIC include)
target_link_libraries(pogo_replay PUBLIC pogo_estimator_core pogo_controller_core pogo_graph_types)

add_executable(pogo_replay_tests test/test_replay.cpp)
target_link_libraries(pogo_replay_tests PRIVATE pogo_replay GTest::gtest_main)
gtest_discover_tests(pogo_replay_tests DISCOVERY_TIMEOUT 60)
target_compile_definitions(pogo_replay_tests PRIVATE POGO_DEPLOY_DIR="${CMAKE_SOURCE_DIR}/deploy")
