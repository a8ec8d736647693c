# pogo experiment heights: the paper's real-robot experiment. The results, their statistics, the summary and the
# figure are pure and tested alone (test/); the command (tools/pogo/experiment_command.cpp) flies.
add_library(pogo_experiment STATIC src/flight_result.cpp src/height_summary.cpp src/motor_power_figure.cpp src/child_process.cpp)
target_include_directories(pogo_experiment PUBLIC include)
target_link_libraries(pogo_experiment PUBLIC pogo_report pogo_sim pogo_figures nlohmann_json::nlohmann_json)

add_executable(pogo_experiment_tests test/test_experiment.cpp)
target_link_libraries(pogo_experiment_tests PRIVATE pogo_experiment GTest::gtest_main)
gtest_discover_tests(pogo_experiment_tests DISCOVERY_TIMEOUT 60)
