#pragma once
// Where the shipped files are, found from the running executable, so that no binary carries the path of
// the tree it was built in: an installed package (/usr/bin/pogo, /usr/share/pogodrone/deploy) and the build
// tree (build/bin/pogo; build/share/pogodrone/deploy is a link to the checkout's deploy/) look alike.

#include <filesystem>

namespace pogo::config {

/// The folder of the running executable (/proc/self/exe); empty if it cannot be read.
std::filesystem::path executable_dir();

/// The deploy folder (launch files, service parameters, dds/profiles.xml, params/): $POGO_DEPLOY_DIR if set,
/// else share/pogodrone/deploy in the nearest ancestor of the executable's folder that has one. Throws
/// std::runtime_error naming where it looked.
std::filesystem::path deploy_dir();

/// The folder for what a run leaves for the next one (the controller's goal store, each host's generated DDS
/// profiles, a discovery server's database): $POGO_STATE_DIR if set, else /tmp/pogo-state-<uid>. Not created here.
std::filesystem::path state_dir();

}  // namespace pogo::config
