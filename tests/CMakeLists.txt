add_subdirectory(benchmarks)
add_subdirectory(interop)
add_subdirectory(faults)
add_subdirectory(readme)

add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:pogo>)

# The graph's integration tests: each a script run with the build's bin/ and deploy/, under the loopback guard when it
# is there, alone on the machine (RUN_SERIAL: they fly real processes against each other's timing).
function(pogo_graph_test name script timeout)
  set(cmd bash ${CMAKE_CURRENT_SOURCE_DIR}/graph/${script} ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR}/deploy)
  if(POGO_LOOPBACK_GUARD)
    add_test(NAME ${name} COMMAND ${POGO_LOOPBACK_GUARD} -- ${cmd})
  else()
    add_test(NAME ${name} COMMAND ${cmd})
  endif()
  set_tests_properties(${name} PROPERTIES RUN_SERIAL TRUE TIMEOUT ${timeout})
endfunction()

# The emulated graph as real processes; its recording is kept for the interop test.
pogo_graph_test(graph_integration test_graph.sh 300)
set_tests_properties(graph_integration PROPERTIES ENVIRONMENT POGO_KEEP_RECORDING=${CMAKE_CURRENT_BINARY_DIR}/graph/flight.mcap)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/graph)
# Two vehicles in one emulated graph (deploy/emulator_two_vehicles.yaml).
pogo_graph_test(graph_two_vehicles test_two_vehicles.sh 300)
# The battery rules on the emulated battery (a nearly empty cell).
pogo_graph_test(graph_battery test_battery.sh 300)
# Hosts whose clocks differ, played by libfaketime: offsets measured, a take-off refused beyond the bound, a step in flight.
pogo_graph_test(graph_clocks test_clocks.sh 300)
# DDS Security tried as an attacker would: no identity, identities without the grant, tampered and expired documents;
# the secured graph flies, records and replays.
pogo_graph_test(graph_security test_security.sh 400)
# The radio bridge against a firmware without the power manager (the CrazySim SITL's TOCs): what it lacks named once,
# pogo param and pogo mission refusing with the reason, a required variable failing the connect at a back-off.
pogo_graph_test(graph_firmware test_firmware.sh 300)
# The mocap bridge on VRPN against a tracker server written apart (two trackers sent apart, Y-up, a sensor binding, a
# silent server, malformed reports).
pogo_graph_test(graph_vrpn test_vrpn.sh 120)
# The demo as README's quick start shows it (deploy/demo.sh), its lines checked against README's sample.
pogo_graph_test(graph_demo test_demo.sh 300)
# The live view: the graph flown while Foxglove's own WebSocket client decodes every channel (npm packages as
# mcap_interop's, in its folder), checked against pogo topic echo.
pogo_graph_test(graph_foxglove test_foxglove.sh 300)
set_tests_properties(graph_foxglove PROPERTIES FIXTURES_REQUIRED reference_reader)
# The live view in headless Chromium: a page decodes pogo/state with Foxglove's readers over the browser's own
# WebSocket while the graph flies (bundled by esbuild from the reference reader's packages); its screenshot is kept
# here as graph/foxglove_page.png.
pogo_graph_test(graph_foxglove_page test_foxglove_page.sh 300)
set_tests_properties(graph_foxglove_page PROPERTIES FIXTURES_REQUIRED reference_reader)
# Goals and e-stops from the live view: off in the shipped file, the path of pogo goal when control.enabled, read-only
# as the bridge's own identity in a secured graph.
pogo_graph_test(graph_foxglove_control test_foxglove_control.sh 300)
set_tests_properties(graph_foxglove_control PROPERTIES FIXTURES_REQUIRED reference_reader)
# The shipped Foxglove layout (deploy/foxglove/) against the graph it shows; the checker shown to fail on damage.
add_test(NAME foxglove_layout COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/foxglove/test_layout.sh ${CMAKE_SOURCE_DIR})
# pogo experiment heights at reduced size (the graph it launches itself).
pogo_graph_test(graph_experiment test_experiment.sh 400)

# The graph over three hosts (network namespaces on a bridge, inside a namespace of the test's own with no route out):
# discovery servers, a killed SERVER, a link cut for 2 s, delay and loss; no loopback guard, as its traffic is on the
# namespaces' own veth links by design and cannot leave them.
add_test(NAME graph_multihost COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/multihost/test_multihost.sh ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR}/deploy)
set_tests_properties(graph_multihost PROPERTIES RUN_SERIAL TRUE TIMEOUT 400)

# The Debian package, unpacked and used with the checkout and the build tree hidden (tests/install).
add_test(NAME install_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
set_tests_properties(install_package PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
