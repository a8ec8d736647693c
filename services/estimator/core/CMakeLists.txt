# The state-estimator core: mocap poses to vehicle states (Kalman filters, gating, tracking loss).
# Pure: no DDS, no clock; the estimator service's main wraps it.
add_library(pogo_estimator_core
  src/counters.cpp
  src/estimator.cpp
  src/half_filter.cpp
  src/kinematics.cpp
  src/params.cpp
  src/vehicle_filter.cpp)
target_include_directories(pogo_estimator_core PUBLIC include)
target_link_libraries(pogo_estimator_core PUBLIC pogo_graph_types pogo_config Eigen3::Eigen)

add_executable(pogo_estimator_core_tests
  test/test_bounce.cpp
  test/test_gating.cpp
  test/test_inputs.cpp
  test/test_params.cpp
  test/test_tracking.cpp
  test/test_tracking_loss.cpp)
target_link_libraries(pogo_estimator_core_tests PRIVATE pogo_estimator_core pogo_sim GTest::gtest_main)
target_compile_definitions(pogo_estimator_core_tests PRIVATE POGO_ESTIMATOR_YAML="${CMAKE_SOURCE_DIR}/deploy/estimator.yaml")
gtest_discover_tests(pogo_estimator_core_tests DISCOVERY_TIMEOUT 60)
