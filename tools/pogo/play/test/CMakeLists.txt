add_executable(pogo_playback_tests test_playback_schedule.cpp test_topic_selection.cpp test_timing_stats.cpp)
target_link_libraries(pogo_playback_tests PRIVATE pogo_playback GTest::gtest_main)
gtest_discover_tests(pogo_playback_tests DISCOVERY_TIMEOUT 60)

# The real `pogo play` against a subscriber in the test: what each recorded schema plays as, and the timing
# on loopback (target: p99 error under 1 ms). Participants: under the loopback guard, one test at a time.
add_executable(pogo_play_tests test_play.cpp)
target_link_libraries(pogo_play_tests PRIVATE pogo_player pogo_schemas pogo_test_support GTest::gtest_main)
target_compile_definitions(pogo_play_tests PRIVATE POGO_BIN="$<TARGET_FILE:pogo>")
add_dependencies(pogo_play_tests pogo)
# The guard traces every system call with strace, which delays each play step by milliseconds on a busy
# machine; so the timing test runs on its own, without the guard (its participants use the loopback-only
# profile; the guarded run of the other tests checks the same endpoints stay on 127.0.0.1).
if(POGO_LOOPBACK_GUARD)
  add_test(NAME pogo_play_tests_under_loopback_guard
           COMMAND ${POGO_LOOPBACK_GUARD} -- $<TARGET_FILE:pogo_play_tests> --gtest_filter=-PogoPlay.RecordedTiming*)
  set_tests_properties(pogo_play_tests_under_loopback_guard PROPERTIES RUN_SERIAL TRUE)
else()
  gtest_discover_tests(pogo_play_tests DISCOVERY_TIMEOUT 60 PROPERTIES RUN_SERIAL TRUE
                       TEST_FILTER -PogoPlay.RecordedTiming*)
endif()
add_test(NAME pogo_play_timing COMMAND pogo_play_tests --gtest_filter=PogoPlay.RecordedTiming*)
set_tests_properties(pogo_play_timing PROPERTIES RUN_SERIAL TRUE TIMEOUT 300)
