# `pogo info FILE`: what a recording holds, or how much of a damaged one could be recovered (pure: the
# report is computed from pogo::mcap::FileInfo; the command in ../info_command.cpp opens the file).
add_library(pogo_info_report STATIC src/info_report.cpp)
target_include_directories(pogo_info_report PUBLIC include)
target_link_libraries(pogo_info_report PUBLIC pogo_mcap nlohmann_json::nlohmann_json)

add_executable(pogo_info_report_tests test/test_info_report.cpp)
target_link_libraries(pogo_info_report_tests PRIVATE pogo_info_report GTest::gtest_main)
gtest_discover_tests(pogo_info_report_tests DISCOVERY_TIMEOUT 60)
