#pragma once
// The controller's goals in force, kept in a small file so that a restarted pogo-controller resumes them
// (the latched goal topic dies with its writer, and the tool that asked has long exited). Written whole
// and renamed into place on every accepted goal, and refreshed once a second, so its `written_ns` says
// how recently a controller was alive: a file older than goal_store.resume_within_s is left unused.
// Each graph has its own file and the file names the graph that wrote it (config::GraphIdentity): a
// controller resumes only its own graph's goals, never those of a graph before it or beside it.
// Reading is total: a missing, damaged or foreign file is an error value, never a crash.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "pogo/config/graph_identity.hpp"
#include "pogo/graph/samples.hpp"
#include "pogo/protocols/result.hpp"

namespace pogo::controller {

struct StoredGoals {
  config::GraphIdentity writer;   ///< the graph whose controller wrote it
  graph::StampNs written_ns = 0;  ///< graph clock of the last write
  std::map<graph::VehicleId, graph::Goal> goals;
};

/// The store's file: `path` as configured, or for "auto" $POGO_STATE_DIR (else /tmp/pogo-state-<uid>)
/// / controller-goals-<graph key>.yaml, so two graphs on one host keep apart.
std::filesystem::path goal_store_path(const std::string& configured, const config::GraphIdentity& graph);

/// Reads a file save_goals wrote; an error for a file that does not name its graph (an older controller's).
proto::Result<StoredGoals> load_goals(const std::filesystem::path& file);

/// A store found beside ours: another graph's, or one no graph will resume.
struct OtherStore {
  std::filesystem::path file;
  proto::Result<StoredGoals> goals;  ///< or why it cannot be read
};
/// Every goal store (controller-goals-*.yaml) in `own`'s folder but `own`, by name.
std::vector<OtherStore> other_stores(const std::filesystem::path& own);

/// Writes every goal and the stamp to a temporary file beside `file` and renames it over `file`.
proto::Status save_goals(const std::filesystem::path& file, const StoredGoals& goals);

}  // namespace pogo::controller
