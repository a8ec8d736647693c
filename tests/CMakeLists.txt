add_subdirectory(benchmarks)
add_subdirectory(interop)
add_subdirectory(faults)

add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:pogo>)

# The emulated graph as real processes, under the loopback guard when it is there.
set(graph_test bash ${CMAKE_CURRENT_SOURCE_DIR}/graph/test_graph.sh ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR}/deploy)
if(POGO_LOOPBACK_GUARD)
  add_test(NAME graph_integration COMMAND ${POGO_LOOPBACK_GUARD} -- ${graph_test})
else()
  add_test(NAME graph_integration COMMAND ${graph_test})
endif()
set_tests_properties(graph_integration PROPERTIES RUN_SERIAL TRUE TIMEOUT 300
                     ENVIRONMENT POGO_KEEP_RECORDING=${CMAKE_CURRENT_BINARY_DIR}/graph/flight.mcap)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/graph)

# Two vehicles in one emulated graph (deploy/emulator_two_vehicles.yaml), under the guard too.
set(two_vehicles_test bash ${CMAKE_CURRENT_SOURCE_DIR}/graph/test_two_vehicles.sh ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR}/deploy)
if(POGO_LOOPBACK_GUARD)
  add_test(NAME graph_two_vehicles COMMAND ${POGO_LOOPBACK_GUARD} -- ${two_vehicles_test})
else()
  add_test(NAME graph_two_vehicles COMMAND ${two_vehicles_test})
endif()
set_tests_properties(graph_two_vehicles PROPERTIES RUN_SERIAL TRUE TIMEOUT 300)

# The battery rules on the emulated battery (a nearly empty cell), under the guard too.
set(battery_test bash ${CMAKE_CURRENT_SOURCE_DIR}/graph/test_battery.sh ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR}/deploy)
if(POGO_LOOPBACK_GUARD)
  add_test(NAME graph_battery COMMAND ${POGO_LOOPBACK_GUARD} -- ${battery_test})
else()
  add_test(NAME graph_battery COMMAND ${battery_test})
endif()
set_tests_properties(graph_battery PROPERTIES RUN_SERIAL TRUE TIMEOUT 300)

# pogo experiment heights at reduced size (the graph it launches itself), under the guard too.
set(experiment_test bash ${CMAKE_CURRENT_SOURCE_DIR}/graph/test_experiment.sh ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR}/deploy)
if(POGO_LOOPBACK_GUARD)
  add_test(NAME graph_experiment COMMAND ${POGO_LOOPBACK_GUARD} -- ${experiment_test})
else()
  add_test(NAME graph_experiment COMMAND ${experiment_test})
endif()
set_tests_properties(graph_experiment PROPERTIES RUN_SERIAL TRUE TIMEOUT 400)

# The Debian package, unpacked and used with the checkout and the build tree hidden (tests/install).
add_test(NAME install_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
set_tests_properties(install_package PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
