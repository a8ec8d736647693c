add_library(pogo_sim
  src/study_params.cpp
  src/study_writer.cpp
  src/run.cpp
  src/sweep.cpp
  src/convergence.cpp
  src/statistics.cpp
  src/stat_format.cpp
  src/robot_findings.cpp)
target_include_directories(pogo_sim PUBLIC include)
target_link_libraries(pogo_sim PUBLIC pogo_control pogo_model pogo_config Threads::Threads)

add_executable(pogo_sim_tests test/test_params.cpp test/test_sweep.cpp test/test_convergence.cpp test/test_statistics.cpp test/test_run_metrics.cpp
  test/test_study_writer.cpp)
target_link_libraries(pogo_sim_tests PRIVATE pogo_sim GTest::gtest_main)
gtest_discover_tests(pogo_sim_tests DISCOVERY_TIMEOUT 60)
