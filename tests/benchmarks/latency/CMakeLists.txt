# The graph latency benchmark: bench_latency.sh runs the graph, the raw Fast DDS
# pair and a hover with pogo_bench_latency, then prints its report. A benchmark, not a timed test.
find_package(nlohmann_json 3 REQUIRED)
add_library(pogo_latency_figures STATIC latency_figures.cpp)
target_include_directories(pogo_latency_figures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pogo_latency_figures PUBLIC pogo_service pogo_report nlohmann_json::nlohmann_json)

add_executable(pogo_bench_latency bench_latency.cpp)
target_link_libraries(pogo_bench_latency PRIVATE pogo_latency_figures pogo_request_client)

add_subdirectory(test)
