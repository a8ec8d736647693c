# The DDS layer: participants from the XML profiles, typed and raw endpoints, the WaitSet trigger.
add_library(pogo_dds src/participant.cpp src/trigger.cpp src/raw_reader.cpp src/raw_key.cpp src/raw_writer.cpp
            src/profile_qos.cpp src/deadline_monitor.cpp src/leading_string_filter.cpp src/security.cpp
            src/security_check.cpp)
target_include_directories(pogo_dds PUBLIC include)
find_package(OpenSSL REQUIRED)  # the security checks (security_check.cpp), as the builtin plugins make them
target_link_libraries(pogo_dds PUBLIC pogo_msgs pogo_protocols_core pogo_config fastrtps fastcdr Threads::Threads PRIVATE OpenSSL::Crypto)

# Clean-up of the shared-memory segments dead participants leave: files only, no Fast DDS (the launcher uses it).
add_library(pogo_dds_shm STATIC src/shm_segments.cpp)
target_include_directories(pogo_dds_shm PUBLIC include)

# Key hashes against the generated types and the deadline arithmetic: no participants, plain unit tests.
add_executable(pogo_dds_key_tests test/test_raw_key.cpp test/test_deadline_monitor.cpp test/test_shm_segments.cpp
               test/test_leading_string_filter.cpp test/test_security.cpp)
target_link_libraries(pogo_dds_key_tests PRIVATE pogo_dds pogo_dds_shm pogo_msgs_examples GTest::gtest_main)
target_compile_definitions(pogo_dds_key_tests PRIVATE POGO_IDL_DIR="${CMAKE_SOURCE_DIR}/idl" POGO_DEPLOY_DIR="${CMAKE_SOURCE_DIR}/deploy")
gtest_discover_tests(pogo_dds_key_tests DISCOVERY_TIMEOUT 60)

# test_raw_writer.cpp before test_dds.cpp: the latter's last test requests the process-wide shutdown.
add_executable(pogo_dds_tests test/test_raw_writer.cpp test/test_dds.cpp)
target_link_libraries(pogo_dds_tests PRIVATE pogo_dds pogo_msgs_examples GTest::gtest_main)
target_compile_definitions(pogo_dds_tests PRIVATE POGO_IDL_DIR="${CMAKE_SOURCE_DIR}/idl")
pogo_add_network_test(pogo_dds_tests)

# The 3-D view fed from raw samples (the live view's and the recorder's derived channels): decoding only, no endpoints.
add_library(pogo_view_feed src/view_feed.cpp)
target_include_directories(pogo_view_feed PUBLIC include)
target_link_libraries(pogo_view_feed PUBLIC pogo_view pogo_msgs_convert)
