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
add_subdirectory(services)
add_subdirectory(mocap)
add_subdirectory(identify)

# One file per verb, each registering itself (commands.hpp): a new verb is its file. An object library, so that every
# verb's registration is linked in (a static library would drop the files nothing refers to).
file(GLOB verb_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_command.cpp)
add_library(pogo_cli OBJECT verb_registry.cpp ${verb_sources})
target_include_directories(pogo_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pogo_cli PUBLIC pogo_request_client pogo_flight pogo_experiment pogo_info_report pogo_player pogo_replay pogo_mcap pogo_report
                      pogo_report_io pogo_figures pogo_sweep_report pogo_topic_census pogo_sim pogo_launch pogo_service pogo_security pogo_fleet pogo_clock_table pogo_service_table pogo_mocap_check pogo_identify_io
                      CLI11::CLI11 nlohmann_json::nlohmann_json)

add_executable(pogo main.cpp)
target_link_libraries(pogo PRIVATE pogo_cli)
target_compile_definitions(pogo PRIVATE POGO_VERSION="${POGO_VERSION}")
include(GNUInstallDirs)
install(TARGETS pogo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(pogo_verbs_tests test/test_verbs.cpp)
target_link_libraries(pogo_verbs_tests PRIVATE pogo_cli GTest::gtest_main)
gtest_discover_tests(pogo_verbs_tests DISCOVERY_TIMEOUT 60)
