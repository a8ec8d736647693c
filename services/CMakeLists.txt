# One folder per service: a thin main over a pure core in common/. common/ here is what the mains share.
include(GNUInstallDirs)
add_subdirectory(common)
add_subdirectory(mocap_bridge)
add_subdirectory(controller)
add_subdirectory(radio_bridge)
add_subdirectory(emulator)
add_subdirectory(estimator)
add_subdirectory(recorder)
