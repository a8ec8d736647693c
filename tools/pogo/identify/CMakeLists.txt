# pogo_identify: the plant's quantities from recorded flights, behind `pogo identify`. Pure (no DDS, no files, no
# clock): the command decodes the recordings and writes the files.
add_library(pogo_identify STATIC
  src/flight_series.cpp
  src/thrust_input.cpp
  src/vertical_model.cpp
  src/windows.cpp
  src/output_error_fit.cpp
  src/identification.cpp
  src/result_files.cpp)
target_include_directories(pogo_identify PUBLIC include)
target_link_libraries(pogo_identify PUBLIC pogo_report pogo_model pogo_crazyflie pogo_sim nlohmann_json::nlohmann_json)

add_executable(pogo_identify_tests test/test_vertical_model.cpp test/test_identify_fit.cpp)
target_link_libraries(pogo_identify_tests PRIVATE pogo_identify GTest::gtest_main)
gtest_discover_tests(pogo_identify_tests DISCOVERY_TIMEOUT 60)

# The figures (gnuplot), for the command.
add_library(pogo_identify_io STATIC src/identify_figures.cpp)
target_link_libraries(pogo_identify_io PUBLIC pogo_identify pogo_figures)
