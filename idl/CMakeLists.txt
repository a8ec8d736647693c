# All topics of the process graph: OMG IDL 4 compiled by fastddsgen at build time into pogo_msgs.
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(POGO_IDL_FILES Common MocapPose VehicleState ControlCommand Goal RadioLinkStatus EmulatorTruth EmulatorControl
    ServiceStatus CommandReply)
set(gen_dir ${CMAKE_BINARY_DIR}/idl_gen/pogo/msg)
set(gen_sources)
set(idl_paths)
foreach(name ${POGO_IDL_FILES})
  list(APPEND idl_paths ${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl)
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
target_include_directories(pogo_msgs SYSTEM PUBLIC ${CMAKE_BINARY_DIR}/idl_gen)
target_link_libraries(pogo_msgs PUBLIC fastcdr fastrtps)

# The same files as self-contained IDL texts for recordings (MCAP "omgidl" schemas); links no DDS.
add_subdirectory(schemas)
