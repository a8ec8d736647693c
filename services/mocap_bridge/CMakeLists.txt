add_subdirectory(core)

add_executable(pogo-mocap-bridge main.cpp)
target_link_libraries(pogo-mocap-bridge PRIVATE pogo_service pogo_mocap_bridge_core)
install(TARGETS pogo-mocap-bridge RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
