add_library(pogo_control
  src/bounce_hover_logic.cpp
  src/planar_controller.cpp
  src/geometric_controller.cpp
  src/bounce_hover_controller.cpp)
target_include_directories(pogo_control PUBLIC include)
target_link_libraries(pogo_control PUBLIC pogo_model Eigen3::Eigen)

# Through the shipped study parameters (common/sim/test/sim_test_support.hpp) and closed-loop runs.
add_executable(pogo_control_tests test/test_controllers.cpp)
target_include_directories(pogo_control_tests PRIVATE ${CMAKE_SOURCE_DIR}/common/sim/test)
target_link_libraries(pogo_control_tests PRIVATE pogo_sim GTest::gtest_main)
gtest_discover_tests(pogo_control_tests DISCOVERY_TIMEOUT 60)
