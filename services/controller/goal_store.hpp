#pragma once
// The controller's goals in force, kept in a small file so that a restarted pogo-controller resumes them
// (the latched goal topic dies with its writer, and the tool that asked has long exited). Written whole
// and renamed into place on every accepted goal, and refreshed once a second, so its `written_ns` says
// how recently a controller was alive: a file older than goal_store.resume_within_s is left unused.
// Reading is total: a missing, damaged or foreign file is an error value, never a crash.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

#include "pogo/graph/samples.hpp"
#include "pogo/protocols/result.hpp"

namespace pogo::controller {

struct StoredGoals {
  graph::StampNs written_ns = 0;  ///< graph clock of the last write
  std::map<graph::VehicleId, graph::Goal> goals;
};

/// The store's file: `path` as configured, or for "auto" $POGO_STATE_DIR (else /tmp/pogo-state-<uid>)
/// / controller-goals-domain-<domain>.yaml, so two graphs on one host keep apart.
std::filesystem::path goal_store_path(const std::string& configured, int domain_id);

/// Writes every goal and the stamp to a temporary file beside `file` and renames it over `file`.
proto::Status save_goals(const std::filesystem::path& file, const StoredGoals& goals);

/// Reads a file save_goals wrote.
proto::Result<StoredGoals> load_goals(const std::filesystem::path& file);

}  // namespace pogo::controller
