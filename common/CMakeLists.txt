# Pure libraries (no DDS, no clock reads: time arrives with the samples), except dds/, the DDS layer
# that only service mains and tools link.
add_subdirectory(config)
add_subdirectory(model)
add_subdirectory(control)
add_subdirectory(sim)
add_subdirectory(protocols)
add_subdirectory(graph)
add_subdirectory(dds)
add_subdirectory(estimation)
add_subdirectory(emulator)
add_subdirectory(flight_control)
add_subdirectory(radio_bridge)
add_subdirectory(mocap_bridge)
