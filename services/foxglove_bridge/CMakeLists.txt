add_subdirectory(core)

find_package(Boost 1.74 REQUIRED)
add_executable(pogo-foxglove-bridge main.cpp websocket_server.cpp)
target_link_libraries(pogo-foxglove-bridge PRIVATE pogo_service pogo_foxglove_bridge_core pogo_schemas pogo_view_feed Boost::boost Threads::Threads)
install(TARGETS pogo-foxglove-bridge RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
