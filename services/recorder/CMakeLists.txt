add_subdirectory(core)

add_executable(pogo-recorder main.cpp run_files.cpp raw_taps.cpp)
target_link_libraries(pogo-recorder PRIVATE pogo_service pogo_recorder_core pogo_schemas pogo_view_feed)
target_compile_definitions(pogo-recorder PRIVATE POGO_VERSION="${POGO_VERSION}")
install(TARGETS pogo-recorder RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
