# `pogo clock`: the table of the graph's clocks and its verdict (pure: computed from the pogo/clock/offset samples
# the command in ../clock_command.cpp reads).
add_library(pogo_clock_table STATIC src/clock_table.cpp)
target_include_directories(pogo_clock_table PUBLIC include)
target_link_libraries(pogo_clock_table PUBLIC pogo_graph_types)

add_executable(pogo_clock_table_tests test/test_clock_table.cpp)
target_link_libraries(pogo_clock_table_tests PRIVATE pogo_clock_table GTest::gtest_main)
gtest_discover_tests(pogo_clock_table_tests DISCOVERY_TIMEOUT 60)
