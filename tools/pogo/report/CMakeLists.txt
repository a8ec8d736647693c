# pogo_report: the flight analysis behind `pogo report`, and the demo metrics `pogo mission` shares with it.
# Pure (no DDS, no files, no clock): the command decodes the recording and writes the files.
add_library(pogo_report STATIC
  src/flight_summary.cpp
  src/flight_report.cpp
  src/summary_markdown.cpp)
target_include_directories(pogo_report PUBLIC include)
target_link_libraries(pogo_report PUBLIC pogo_graph_types)

add_subdirectory(test)
