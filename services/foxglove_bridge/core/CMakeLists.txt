# The live view's core: the Foxglove WebSocket server's channels, clients, subscriptions and bounded queues, and its
# parameters (no network, no DDS, no clock).
find_package(nlohmann_json 3 REQUIRED)
add_library(pogo_foxglove_bridge_core src/hub.cpp src/params.cpp src/goal_desk.cpp src/latency_histogram.cpp)
target_include_directories(pogo_foxglove_bridge_core PUBLIC include)
target_link_libraries(pogo_foxglove_bridge_core PUBLIC pogo_foxglove pogo_config pogo_view PRIVATE nlohmann_json::nlohmann_json)

add_executable(pogo_foxglove_bridge_core_tests test/test_hub.cpp test/test_params.cpp test/test_goal_desk.cpp test/test_latency_histogram.cpp)
target_link_libraries(pogo_foxglove_bridge_core_tests PRIVATE pogo_foxglove_bridge_core nlohmann_json::nlohmann_json GTest::gtest_main)
gtest_discover_tests(pogo_foxglove_bridge_core_tests DISCOVERY_TIMEOUT 60)
target_compile_definitions(pogo_foxglove_bridge_core_tests PRIVATE POGO_FOXGLOVE_BRIDGE_YAML="${CMAKE_SOURCE_DIR}/deploy/foxglove_bridge.yaml")
