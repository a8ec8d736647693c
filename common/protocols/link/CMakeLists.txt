find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)

add_library(pogo_link src/uri.cpp src/udp_link.cpp src/crazyradio_link.cpp src/libusb_transport.cpp src/shared_radio.cpp src/link_opener.cpp)
target_include_directories(pogo_link PUBLIC include)
target_link_libraries(pogo_link PUBLIC pogo_crtp pogo_protocols_core PRIVATE PkgConfig::LIBUSB)

add_executable(pogo_link_tests test/test_uri.cpp test/test_udp_link.cpp test/test_crazyradio_link.cpp test/test_shared_radio.cpp)
target_link_libraries(pogo_link_tests PRIVATE pogo_link GTest::gtest_main)
pogo_add_network_test(pogo_link_tests)
