# OptiTrack NatNet (Motive streaming): codec for bitstreams 3.0-4.1, up-axis conversion, a UDP client
# and a server that stands in for Motive. The libFuzzer entry point in fuzz/ is built separately.
add_library(pogo_natnet
  src/axis.cpp
  src/byte_count.cpp
  src/client.cpp
  src/dispatch.cpp
  src/frame_codec.cpp
  src/message.cpp
  src/model_def_codec.cpp
  src/requests.cpp
  src/server.cpp
  src/version.cpp
  src/wire_reader.cpp
  src/wire_writer.cpp)
target_include_directories(pogo_natnet PUBLIC include)
target_link_libraries(pogo_natnet PUBLIC pogo_protocols_core)

add_executable(pogo_natnet_tests
  test/golden.cpp
  test/test_axis.cpp
  test/test_bad_input.cpp
  test/test_client_server.cpp
  test/test_frame_golden.cpp
  test/test_fuzz_corpus.cpp
  test/test_message.cpp
  test/test_model_def_golden.cpp
  test/test_round_trip.cpp)
target_link_libraries(pogo_natnet_tests PRIVATE pogo_natnet GTest::gtest_main)
target_compile_definitions(pogo_natnet_tests PRIVATE
  POGO_NATNET_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus")
pogo_add_network_test(pogo_natnet_tests)
