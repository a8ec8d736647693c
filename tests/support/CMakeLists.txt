# Helpers the test suites share: temporary folders, text files, and running a binary with its output
# captured in files. Header-only; links nothing but the standard library.
add_library(pogo_test_support INTERFACE)
target_include_directories(pogo_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
