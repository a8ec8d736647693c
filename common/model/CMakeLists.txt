add_library(pogo_model
  src/params.cpp
  src/planar_plant.cpp
  src/notebook_plant.cpp
  src/quad_plant.cpp
  src/rotor_noise.cpp
  src/rotor_allocation.cpp)
target_include_directories(pogo_model PUBLIC include)
target_link_libraries(pogo_model PUBLIC Eigen3::Eigen)
