find_package(benchmark REQUIRED)
add_executable(pogo_bench bench_sim.cpp)
target_link_libraries(pogo_bench PRIVATE pogo_sim benchmark::benchmark)
