# Crazyflie 2.1 hardware facts shared by the emulated Crazyflie and the radio bridge.
add_library(pogo_crazyflie src/thrust_curve.cpp)
target_include_directories(pogo_crazyflie PUBLIC include)
