add_library(pogo_config src/param_file.cpp src/install_paths.cpp)
target_include_directories(pogo_config PUBLIC include)
target_link_libraries(pogo_config PUBLIC Eigen3::Eigen yaml-cpp)
