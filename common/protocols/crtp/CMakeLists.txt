add_library(pogo_crtp src/packet.cpp)
target_include_directories(pogo_crtp PUBLIC include)
target_link_libraries(pogo_crtp PUBLIC pogo_protocols_core)
