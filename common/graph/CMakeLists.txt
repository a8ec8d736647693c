# Plain sample types that the service cores exchange with their thin DDS mains (no DDS here).
add_library(pogo_graph_types INTERFACE)
target_include_directories(pogo_graph_types INTERFACE include)
target_link_libraries(pogo_graph_types INTERFACE pogo_control Eigen3::Eigen)
