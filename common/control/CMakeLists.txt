add_library(pogo_control
  src/bounce_hover_logic.cpp
  src/planar_controller.cpp
  src/geometric_controller.cpp
  src/bounce_hover_controller.cpp)
target_include_directories(pogo_control PUBLIC include)
target_link_libraries(pogo_control PUBLIC pogo_model Eigen3::Eigen)
