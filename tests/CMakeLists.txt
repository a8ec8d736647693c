add_executable(pogo_unit_tests
  test_params.cpp
  test_planar_plant.cpp
  test_quad_plant.cpp
  test_controllers.cpp
  test_sweep.cpp)
target_link_libraries(pogo_unit_tests PRIVATE pogo_sim GTest::gtest_main)
gtest_discover_tests(pogo_unit_tests DISCOVERY_TIMEOUT 60)

add_subdirectory(benchmarks)

add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:pogo>)
