#pragma once
// The launch file of a fleet's graph: the shipped graph (deploy/emulator.yaml, or deploy/lab.yaml for Crazyradios)
// included as it is, with only what depends on the vehicles given to each service as --set overrides of its shipped
// parameter file (the emulator's and the mocap bridge's vehicles, the controller's ids and goal box) and one --link
// per vehicle for the radio bridge. Every other parameter stays in the shipped files, so a lab that edits
// deploy/controller.yaml changes every fleet's controller without generating again.

#include <string>

#include "pogo/fleet/fleet.hpp"

namespace pogo::fleet {

/// The launch file's text. deploy_dir: the folder of the shipped launch and parameter files (absolute, so the file
/// works from anywhere); described_by: the description's path, named in the header.
std::string launch_file_text(const Fleet& fleet, const std::string& deploy_dir, const std::string& described_by);

}  // namespace pogo::fleet
