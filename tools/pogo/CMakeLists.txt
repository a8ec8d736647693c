find_package(nlohmann_json 3 REQUIRED)
add_subdirectory(launch)
add_subdirectory(replay)
add_subdirectory(info)
add_subdirectory(play)
add_subdirectory(report)
# The asking side of acknowledged requests (goals, emulator controls), for the tools and the benchmarks.
add_library(pogo_request_client STATIC request_client.cpp)
target_include_directories(pogo_request_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pogo_request_client PUBLIC pogo_service)

add_library(pogo_cli STATIC
  launch_command.cpp
  goal_command.cpp
  topic_command.cpp
  topic_census.cpp
  mission_command.cpp
  emulator_command.cpp
  sim_command.cpp
  info_command.cpp
  sweep_command.cpp
  sweep_report.cpp
  plot.cpp
  series_csv.cpp
  play_command.cpp
  flight_recording.cpp
  report_figures.cpp
  report_command.cpp
  replay_command.cpp)
target_include_directories(pogo_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pogo_cli PUBLIC pogo_request_client pogo_info_report pogo_player pogo_replay pogo_mcap pogo_report pogo_sim pogo_launch pogo_service CLI11::CLI11 nlohmann_json::nlohmann_json)

add_executable(pogo main.cpp)
target_link_libraries(pogo PRIVATE pogo_cli)
include(GNUInstallDirs)
install(TARGETS pogo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(pogo_cli_tests test/test_topic_census.cpp)
target_link_libraries(pogo_cli_tests PRIVATE pogo_cli GTest::gtest_main)
gtest_discover_tests(pogo_cli_tests DISCOVERY_TIMEOUT 60)
