cmake_minimum_required(VERSION 3.25)
project(pogodrone VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The version recordings name in their metadata: the release plus the commit at configure time.
execute_process(COMMAND git -C ${CMAKE_SOURCE_DIR} describe --always --dirty OUTPUT_VARIABLE POGO_GIT_DESCRIBE
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
set(POGO_VERSION "${PROJECT_VERSION}")
if(POGO_GIT_DESCRIBE)
  set(POGO_VERSION "${PROJECT_VERSION}+g${POGO_GIT_DESCRIBE}")
endif()
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(POGO_WERROR "Treat warnings as errors (CI turns this on)" OFF)
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# GCC 12 reports a false -Wrestrict inside std::string's operator+ (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)
endif()
if(POGO_WERROR)
  add_compile_options(-Werror)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Tests that open sockets run under the workplace's loopback guard when it is there (CI has it beside
# the checkout): it fails the test on any bind, send or multicast join outside 127.0.0.0/8.
find_program(POGO_LOOPBACK_GUARD loopback-guard PATHS ${CMAKE_SOURCE_DIR}/../shared/tools NO_DEFAULT_PATH)
function(pogo_add_network_test target)
  if(POGO_LOOPBACK_GUARD)
    add_test(NAME ${target}_under_loopback_guard COMMAND ${POGO_LOOPBACK_GUARD} -- $<TARGET_FILE:${target}>)
    set_tests_properties(${target}_under_loopback_guard PROPERTIES RUN_SERIAL TRUE)
  else()
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES RUN_SERIAL TRUE)
  endif()
endfunction()

option(POGO_FUZZ "Build only the protocol decoders and their libFuzzer targets (clang, ASan + UBSan)" OFF)
if(POGO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "POGO_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined -g -O1)
  add_link_options(-fsanitize=address,undefined)
  find_package(Threads REQUIRED)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests/support)
  add_subdirectory(common/protocols)
  add_subdirectory(common/mcap)
  add_subdirectory(tests/fuzz)
  return()
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

enable_testing()
find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(tests/support)
add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(services)
add_subdirectory(tools)
add_subdirectory(deploy)
add_subdirectory(tests)

# A Debian package of the binaries and the deploy files (cmake --build build --target package, or cpack -G DEB
# in build/): /usr/bin/pogo and the services, /usr/share/pogodrone/deploy; the library dependencies from
# dpkg-shlibdeps.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME pogodrone)
set(CPACK_PACKAGE_VENDOR "PogoDrone")
set(CPACK_PACKAGE_CONTACT "PogoDrone maintainers <pogodrone@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "PogoDrone stack: a bouncing quadrotor's simulator, controllers and distributed real-time graph")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "gnuplot-nox, openssl")  # pogo report and pogo sweep --out draw figures with it; pogo security runs openssl
set(CPACK_DEBIAN_PACKAGE_SECTION science)
include(CPack)
