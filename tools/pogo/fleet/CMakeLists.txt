# pogo_fleet: a fleet described once (fleet.hpp) and the launch file of its graph generated from it (fleet_launch.hpp).
add_library(pogo_fleet STATIC src/fleet.cpp src/fleet_launch.cpp)
target_include_directories(pogo_fleet PUBLIC include)
target_link_libraries(pogo_fleet PUBLIC pogo_config Eigen3::Eigen PRIVATE pogo_link pogo_protocols_core)

# The generated graph is checked by the services' own parameter loaders.
add_executable(pogo_fleet_tests test/test_fleet.cpp)
target_link_libraries(pogo_fleet_tests PRIVATE pogo_fleet pogo_launch pogo_emulator_core pogo_controller_core pogo_mocap_bridge_core pogo_radio_bridge_core
                      pogo_test_support GTest::gtest_main)
target_compile_definitions(pogo_fleet_tests PRIVATE POGO_DEPLOY_DIR="${CMAKE_SOURCE_DIR}/deploy")
gtest_discover_tests(pogo_fleet_tests DISCOVERY_TIMEOUT 60)
