# Crazyflie 2.1 hardware facts shared by the emulated Crazyflie and the radio bridge.
add_library(pogo_crazyflie src/thrust_curve.cpp src/felt_touchdown.cpp)
target_include_directories(pogo_crazyflie PUBLIC include)

add_executable(pogo_crazyflie_tests test/test_felt_touchdown.cpp)
target_link_libraries(pogo_crazyflie_tests PRIVATE pogo_crazyflie GTest::gtest_main)
gtest_discover_tests(pogo_crazyflie_tests DISCOVERY_TIMEOUT 60)
