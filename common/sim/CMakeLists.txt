add_library(pogo_sim
  src/study_params.cpp
  src/run.cpp
  src/sweep.cpp)
target_include_directories(pogo_sim PUBLIC include)
target_link_libraries(pogo_sim PUBLIC pogo_control pogo_model pogo_config Threads::Threads)
