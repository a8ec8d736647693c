add_library(pogo_crtp
  src/packet.cpp
  src/quaternion.cpp
  src/commander.cpp
  src/generic_setpoint.cpp
  src/localization.cpp
  src/supervisor.cpp
  src/link.cpp
  src/console.cpp
  src/var_types.cpp
  src/toc.cpp
  src/toc_cache.cpp
  src/log.cpp
  src/param.cpp
  src/platform.cpp
  src/mem.cpp
  src/config_block.cpp
  src/codec.cpp)
target_include_directories(pogo_crtp PUBLIC include)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(pogo_crtp PUBLIC pogo_protocols_core PRIVATE nlohmann_json::nlohmann_json)

add_executable(pogo_crtp_tests
  test/test_quaternion.cpp
  test/test_commander.cpp
  test/test_generic_setpoint.cpp
  test/test_localization.cpp
  test/test_supervisor_link.cpp
  test/test_codec.cpp
  test/test_var_types.cpp
  test/test_toc.cpp
  test/test_log.cpp
  test/test_param.cpp
  test/test_mem_platform.cpp)
target_link_libraries(pogo_crtp_tests PRIVATE pogo_crtp GTest::gtest_main)
gtest_discover_tests(pogo_crtp_tests DISCOVERY_TIMEOUT 60)

# fuzz/fuzz_crtp.cpp is a libFuzzer entry point; the fuzz build wires it up, not this file.
