# The state-estimator core: mocap poses to vehicle states (Kalman filters, gating, tracking loss).
# Pure: no DDS, no clock; the estimator service's main wraps it.
add_library(pogo_estimation
  src/counters.cpp
  src/estimator.cpp
  src/half_filter.cpp
  src/kinematics.cpp
  src/params.cpp
  src/vehicle_filter.cpp)
target_include_directories(pogo_estimation PUBLIC include)
target_link_libraries(pogo_estimation PUBLIC pogo_graph_types pogo_config Eigen3::Eigen)

add_executable(pogo_estimation_tests
  test/test_bounce.cpp
  test/test_gating.cpp
  test/test_inputs.cpp
  test/test_params.cpp
  test/test_tracking.cpp
  test/test_tracking_loss.cpp)
target_link_libraries(pogo_estimation_tests PRIVATE pogo_estimation pogo_sim GTest::gtest_main)
target_compile_definitions(pogo_estimation_tests PRIVATE POGO_ESTIMATOR_YAML="${CMAKE_SOURCE_DIR}/deploy/estimator.yaml")
gtest_discover_tests(pogo_estimation_tests DISCOVERY_TIMEOUT 60)
