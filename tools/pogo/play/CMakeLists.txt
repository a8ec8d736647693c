# `pogo play`: pogo_playback is the pure core (when each message is due, which topics play under which
# names, timing statistics; no clock, no DDS); pogo_player republishes a recording with it over raw writers.
add_library(pogo_playback STATIC src/playback_schedule.cpp src/topic_selection.cpp src/timing_stats.cpp)
target_include_directories(pogo_playback PUBLIC include)
target_link_libraries(pogo_playback PUBLIC pogo_graph_types)

add_library(pogo_player STATIC src/player.cpp)
target_link_libraries(pogo_player PUBLIC pogo_playback pogo_dds pogo_mcap)

add_subdirectory(test)
