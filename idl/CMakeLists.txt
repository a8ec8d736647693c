# All topics of the process graph: OMG IDL 4, the one source of every topic type. fastddsgen compiles them into
# pogo_msgs; idl/codegen/generate.py, the one reader of the IDL at build time, derives the rest (the cores' plain
# samples, the converters, JSON, the typed topic table of topics.txt, the graph of graph.txt, the recordings' schemas). Adding a topic: its .idl file here, one line in topics.txt.
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(FASTDDSGEN fastddsgen REQUIRED)

file(GLOB idl_paths CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.idl)
set(POGO_IDL_FILES)
foreach(path ${idl_paths})
  get_filename_component(name ${path} NAME_WE)
  list(APPEND POGO_IDL_FILES ${name})
endforeach()
set(POGO_IDL_FILES ${POGO_IDL_FILES} PARENT_SCOPE)
set(gen_root ${CMAKE_BINARY_DIR}/idl_gen)
set(gen_dir ${gen_root}/pogo/msg)
set(gen_sources)
foreach(name ${POGO_IDL_FILES})
  list(APPEND gen_sources ${gen_dir}/${name}.cxx ${gen_dir}/${name}PubSubTypes.cxx)
endforeach()
add_custom_command(
  OUTPUT ${gen_sources}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}
  COMMAND ${FASTDDSGEN} -replace -I ${CMAKE_CURRENT_SOURCE_DIR} -d ${gen_dir} ${idl_paths} > ${gen_dir}/fastddsgen.log
  DEPENDS ${idl_paths}
  COMMENT "fastddsgen: generating the topic types from idl/"
  VERBATIM)

add_library(pogo_msgs ${gen_sources})
# Generated code: not ours to warn about.
target_compile_options(pogo_msgs PRIVATE -w)
target_include_directories(pogo_msgs SYSTEM PUBLIC ${gen_root})
target_link_libraries(pogo_msgs PUBLIC fastcdr fastrtps)

# What generate.py derives. The plain samples go to their own folder: the cores' include path holds no DDS header.
set(POGO_PLAIN_INCLUDE_DIR ${CMAKE_BINARY_DIR}/idl_plain PARENT_SCOPE)
set(codegen_dir ${CMAKE_CURRENT_SOURCE_DIR}/codegen)
set(codegen_outputs ${CMAKE_BINARY_DIR}/idl_plain/pogo/graph/samples.hpp ${CMAKE_BINARY_DIR}/idl_plain/pogo/graph/service_names.hpp ${gen_root}/pogo/msg/convert.hpp
    ${gen_root}/pogo/msg/convert.cpp ${gen_root}/pogo/msg/json.hpp ${gen_root}/pogo/msg/json.cpp
    ${gen_root}/pogo/dds/topics.hpp ${gen_root}/pogo/dds/graph.hpp ${gen_root}/pogo/dds/frame_pairs.hpp ${gen_root}/pogo/dds/key_layouts.hpp
    ${gen_root}/pogo/msg/examples.hpp ${gen_root}/pogo/msg/examples.cpp ${gen_root}/pogo/schemas/schemas.cpp
    ${CMAKE_BINARY_DIR}/idl_plain/pogo/foxglove/msg.hpp ${gen_root}/pogo/foxglove/msg.cpp)
# Foxglove's own schemas (module foxglove): not topics of the graph, the derived channels' types.
file(GLOB foxglove_idl_paths CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/foxglove/*.idl)
# generate.py rewrites only the files whose text changed, so that an IDL edit recompiles only what it changes; the
# stamp records that it ran, so an edit that changes no output (a comment) does not rerun it on every build.
set(codegen_stamp ${CMAKE_CURRENT_BINARY_DIR}/generate.stamp)
# The set of IDL files, rewritten only when it changes: a removed .idl reruns the generator too (DEPENDS sees only
# the files that exist, so without this the generated code would keep the removed type).
string(REPLACE ";" "\n" idl_list "${POGO_IDL_FILES}")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/idl_files.txt CONTENT "${idl_list}\n")
add_custom_command(
  OUTPUT ${codegen_stamp}
  BYPRODUCTS ${codegen_outputs}
  COMMAND ${Python3_EXECUTABLE} ${codegen_dir}/generate.py --idl ${CMAKE_CURRENT_SOURCE_DIR}
          --topics ${CMAKE_CURRENT_SOURCE_DIR}/topics.txt --graph ${CMAKE_CURRENT_SOURCE_DIR}/graph.txt --plain-out ${CMAKE_BINARY_DIR}/idl_plain --out ${gen_root}
          --foxglove-idl ${CMAKE_CURRENT_SOURCE_DIR}/foxglove
  COMMAND ${CMAKE_COMMAND} -E touch ${codegen_stamp}
  DEPENDS ${idl_paths} ${foxglove_idl_paths} ${CMAKE_CURRENT_BINARY_DIR}/idl_files.txt ${CMAKE_CURRENT_SOURCE_DIR}/topics.txt
          ${CMAKE_CURRENT_SOURCE_DIR}/graph.txt ${codegen_dir}/generate.py
          ${codegen_dir}/idl_model.py ${codegen_dir}/emit_examples.py ${codegen_dir}/emit_schemas.py ${codegen_dir}/emit_foxglove.py
  COMMENT "generate.py: the plain samples, converters, JSON and topic table from idl/"
  VERBATIM)
add_custom_target(pogo_idl_generated DEPENDS ${codegen_stamp})
add_dependencies(pogo_msgs pogo_idl_generated)

# Between the plain samples and the wire types, and the wire types as JSON: for mains and tools.
add_library(pogo_msgs_convert ${gen_root}/pogo/msg/convert.cpp ${gen_root}/pogo/msg/json.cpp)
target_link_libraries(pogo_msgs_convert PUBLIC pogo_msgs pogo_graph_types nlohmann_json::nlohmann_json)

# For tests of the wire (interop, raw endpoints): a sample of every type, and its reference JSON.
add_library(pogo_msgs_examples ${gen_root}/pogo/msg/examples.cpp)
target_link_libraries(pogo_msgs_examples PUBLIC pogo_msgs)

add_executable(pogo_msgs_convert_tests test/test_convert.cpp test/test_json.cpp)
target_link_libraries(pogo_msgs_convert_tests PRIVATE pogo_msgs_convert GTest::gtest_main)
gtest_discover_tests(pogo_msgs_convert_tests DISCOVERY_TIMEOUT 60)

# The generators on fixtures (what they accept, what they refuse, the code they emit compiles and behaves).
add_test(NAME pogo_idl_codegen_tests COMMAND ${Python3_EXECUTABLE} ${codegen_dir}/test/test_codegen.py)

# The topic table of docs/design.md is the declaration's (readme_table.py rewrites it; this says when it is stale).
add_test(NAME readme_topic_table
         COMMAND ${Python3_EXECUTABLE} ${codegen_dir}/readme_table.py --idl ${CMAKE_CURRENT_SOURCE_DIR}
                 --topics ${CMAKE_CURRENT_SOURCE_DIR}/topics.txt --graph ${CMAKE_CURRENT_SOURCE_DIR}/graph.txt
                 --readme ${CMAKE_SOURCE_DIR}/docs/design.md --check)

# Foxglove's schemas as plain structs with their CDR encoders and schema texts (the live view's and the recorder's
# derived channels: frame transforms, scenes, log lines); links no DDS.
add_library(pogo_foxglove_msg ${gen_root}/pogo/foxglove/msg.cpp)
add_dependencies(pogo_foxglove_msg pogo_idl_generated)
target_include_directories(pogo_foxglove_msg PUBLIC ${CMAKE_BINARY_DIR}/idl_plain)
target_link_libraries(pogo_foxglove_msg PUBLIC pogo_foxglove)

# The same files as self-contained IDL texts for recordings (MCAP "omgidl" schemas); links no DDS.
add_subdirectory(schemas)
