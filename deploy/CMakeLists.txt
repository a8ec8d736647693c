# The shipped files: launch files, service parameters, DDS profiles, the study's parameter sets. Every binary
# finds them at share/pogodrone/deploy in a folder above its own (common/config install_paths.hpp): in the build
# tree that is a link to this folder, so the checkout works as it is and no binary carries the checkout's path.
include(GNUInstallDirs)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/pogodrone)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/share/pogodrone/deploy SYMBOLIC)
# deploy/pogo is the checkout's driver (packages, build, tests): not for an installed system.
install(DIRECTORY ./ DESTINATION ${CMAKE_INSTALL_DATADIR}/pogodrone/deploy
        PATTERN pogo EXCLUDE PATTERN CMakeLists.txt EXCLUDE)
