# The shared libraries, below every service: pure ones (no DDS, no clock reads: time arrives with the samples)
#   math            model (the plants), control (controllers, Bounce-Hover logic, energy), sim (runs, the sweep),
#                   crazyflie (the vehicle's measured constants)
#   infrastructure  config (strict YAML parameters, install paths), protocols (NatNet, VRPN, CRTP, links),
#                   mcap (recordings), dds (the DDS layer: only service mains and tools link it)
#   sample types    graph (the plain samples generated from idl/, stamps, service names)
#   views           view (the graph in Foxglove's 3-D schemas, for the live view and the recorder)
# Each service's core lives beside its main in services/<name>/core.
add_subdirectory(config)
add_subdirectory(model)
add_subdirectory(control)
add_subdirectory(sim)
add_subdirectory(protocols)
add_subdirectory(graph)
add_subdirectory(crazyflie)
add_subdirectory(dds)
add_subdirectory(mcap)
add_subdirectory(view)
