add_executable(pogo_playback_tests test_playback_schedule.cpp test_topic_selection.cpp test_timing_stats.cpp)
target_link_libraries(pogo_playback_tests PRIVATE pogo_playback GTest::gtest_main)
gtest_discover_tests(pogo_playback_tests DISCOVERY_TIMEOUT 60)

# The real `pogo play` against a subscriber in the test: what each recorded schema plays as, and the timing
# on loopback (issue 5: p99 error under 1 ms). Participants: under the loopback guard, one test at a time.
add_executable(pogo_play_tests test_play.cpp)
target_link_libraries(pogo_play_tests PRIVATE pogo_player pogo_schemas GTest::gtest_main)
target_compile_definitions(pogo_play_tests PRIVATE POGO_BIN="$<TARGET_FILE:pogo>")
add_dependencies(pogo_play_tests pogo)
pogo_add_network_test(pogo_play_tests)
