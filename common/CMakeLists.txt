# Pure libraries: no DDS, no clock reads. Time arrives with the samples.
add_subdirectory(config)
add_subdirectory(model)
add_subdirectory(control)
add_subdirectory(sim)
add_subdirectory(protocols)
add_subdirectory(graph)
