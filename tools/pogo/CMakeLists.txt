find_package(nlohmann_json 3 REQUIRED)
add_subdirectory(launch)
add_subdirectory(replay)
add_subdirectory(info)
add_subdirectory(play)
add_subdirectory(report)
add_subdirectory(figures)
add_subdirectory(sweep)
add_subdirectory(topic)
add_subdirectory(requests)
add_subdirectory(flight)
add_subdirectory(experiment)
add_subdirectory(security)
add_subdirectory(fleet)
add_subdirectory(clock)

# One file per verb: each wires its options to the libraries above.
add_library(pogo_cli STATIC
  launch_command.cpp
  goal_command.cpp
  topic_command.cpp
  mission_command.cpp
  experiment_command.cpp
  param_command.cpp
  clock_command.cpp
  security_command.cpp
  fleet_command.cpp
  emulator_command.cpp
  sim_command.cpp
  info_command.cpp
  sweep_command.cpp
  play_command.cpp
  report_command.cpp
  replay_command.cpp)
target_include_directories(pogo_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pogo_cli PUBLIC pogo_request_client pogo_flight pogo_experiment pogo_info_report pogo_player pogo_replay pogo_mcap pogo_report
                      pogo_report_io pogo_figures pogo_sweep_report pogo_topic_census pogo_sim pogo_launch pogo_service pogo_security pogo_fleet pogo_clock_table
                      CLI11::CLI11 nlohmann_json::nlohmann_json)

add_executable(pogo main.cpp)
target_link_libraries(pogo PRIVATE pogo_cli)
include(GNUInstallDirs)
install(TARGETS pogo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
