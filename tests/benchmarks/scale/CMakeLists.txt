# The benchmark of scale (issue 14): bench_scale.sh flies emulated fleets of several sizes and pogo_bench_scale makes
# the figures. A benchmark, not a timed test; the figures' arithmetic is tested in test/.
find_package(nlohmann_json 3 REQUIRED)
add_library(pogo_scale_figures STATIC scale_figures.cpp)
target_include_directories(pogo_scale_figures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pogo_scale_figures PUBLIC pogo_latency_figures pogo_service pogo_report nlohmann_json::nlohmann_json)

add_executable(pogo_bench_scale bench_scale.cpp)
target_link_libraries(pogo_bench_scale PRIVATE pogo_scale_figures pogo_figures CLI11::CLI11)

add_executable(pogo_scale_figures_tests test_scale_figures.cpp)
target_link_libraries(pogo_scale_figures_tests PRIVATE pogo_scale_figures GTest::gtest_main)
gtest_discover_tests(pogo_scale_figures_tests DISCOVERY_TIMEOUT 60)
