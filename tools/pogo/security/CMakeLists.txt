# `pogo security`: the graph's identities and what each may do (roles), the governance and permissions documents, and
# the openssl command line that makes and checks the certificates and signatures.
add_library(pogo_security STATIC src/roles.cpp src/documents.cpp src/openssl_cli.cpp)
target_include_directories(pogo_security PUBLIC include)
target_link_libraries(pogo_security PUBLIC pogo_dds pogo_graph_types)

add_executable(pogo_security_tests test/test_documents.cpp test/test_openssl_cli.cpp)
target_link_libraries(pogo_security_tests PRIVATE pogo_security GTest::gtest_main)
gtest_discover_tests(pogo_security_tests DISCOVERY_TIMEOUT 60)
