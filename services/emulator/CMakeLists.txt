add_executable(pogo-emulator main.cpp)
target_link_libraries(pogo-emulator PRIVATE pogo_service pogo_emulator_core pogo_natnet)
