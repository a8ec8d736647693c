# pogo_report: the flight analysis behind `pogo report`, and the demo metrics `pogo mission` shares with it.
# Pure (no DDS, no files, no clock): the command decodes the recording and writes the files.
add_library(pogo_report STATIC
  src/flight_summary.cpp
  src/fleet_summary.cpp
  src/flight_report.cpp
  src/summary_markdown.cpp
  src/telemetry_energy.cpp
  src/landing_meter.cpp
  src/landing_json.cpp)
target_include_directories(pogo_report PUBLIC include)
target_link_libraries(pogo_report PUBLIC pogo_graph_types pogo_control pogo_crazyflie pogo_sim nlohmann_json::nlohmann_json)

# Reading a recording into the report's samples, and drawing the report's figures: for `pogo report` and
# `pogo replay` (decodes CDR with the generated types; writes files).
add_library(pogo_report_io STATIC src/flight_recording.cpp src/report_figures.cpp)
target_link_libraries(pogo_report_io PUBLIC pogo_report pogo_mcap pogo_dds pogo_msgs_convert pogo_figures)

add_subdirectory(test)
