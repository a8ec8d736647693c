# Plain sample types that the service cores exchange with their thin DDS mains (no DDS here): samples.hpp is
# generated from idl/ (idl/codegen/generate.py), ids.hpp and stamps.hpp are written by hand.
add_library(pogo_graph_types INTERFACE)
target_include_directories(pogo_graph_types INTERFACE include ${POGO_PLAIN_INCLUDE_DIR})
target_link_libraries(pogo_graph_types INTERFACE pogo_control Eigen3::Eigen)
add_dependencies(pogo_graph_types pogo_idl_generated)
