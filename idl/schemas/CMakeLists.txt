# pogo_schemas: the self-contained IDL text of every topic type (MCAP "omgidl" schemas), generated from the
# same POGO_IDL_FILES as pogo_msgs, so a change in idl/ (an edit, a new or removed file) regenerates it. Links no DDS.
set(schemas_source ${CMAKE_CURRENT_BINARY_DIR}/pogo_schemas_generated.cpp)
set(generator ${CMAKE_CURRENT_SOURCE_DIR}/generate_schemas.cmake)
get_filename_component(idl_dir ${CMAKE_CURRENT_SOURCE_DIR} DIRECTORY)
string(REPLACE ";" "," idl_names "${POGO_IDL_FILES}")
add_custom_command(
  OUTPUT ${schemas_source}
  COMMAND ${CMAKE_COMMAND} -DIDL_DIR=${idl_dir} -DIDL_NAMES=${idl_names}
          -DOUTPUT=${schemas_source} -P ${generator}
  DEPENDS ${idl_paths} ${CMAKE_BINARY_DIR}/idl/idl_files.txt ${generator}
  COMMENT "generate_schemas: embedding the IDL schemas of idl/"
  VERBATIM)

add_library(pogo_schemas src/find.cpp ${schemas_source})
target_include_directories(pogo_schemas PUBLIC include)

# The topic table is a header of the DDS layer; the test reads it (and the generated types' key flags)
# without pogo_schemas itself linking DDS.
add_executable(pogo_schemas_tests test/test_schemas.cpp)
target_include_directories(pogo_schemas_tests PRIVATE ${CMAKE_SOURCE_DIR}/common/dds/include)
target_link_libraries(pogo_schemas_tests PRIVATE pogo_schemas pogo_msgs GTest::gtest_main)
gtest_discover_tests(pogo_schemas_tests DISCOVERY_TIMEOUT 60)

# The generator itself on fixtures: nested includes (each file once), guards, unkeyed and nested-module
# structs, comments.
add_test(NAME pogo_schemas_generator
         COMMAND ${CMAKE_COMMAND} -DGENERATOR=${generator} -DFIXTURES=${CMAKE_CURRENT_SOURCE_DIR}/test/fixtures
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/generator_test -P ${CMAKE_CURRENT_SOURCE_DIR}/test/test_generator.cmake)
