#pragma once
// Which of the pose topic's readers the bridge waits for before it streams (wait_for_subscribers.readers in
// deploy/mocap_bridge.yaml), so that a recording holds the estimator's whole input.

#include <cstddef>
#include <string>
#include <vector>

namespace pogo::mocap_bridge {

/// How many of `readers` (launch process names) to wait for. `graph` is the launcher's list of the processes it
/// starts (POGO_GRAPH_PROCESSES, space-separated): only the readers in it count, so a graph launched with
/// --skip recorder does not wait for a recorder. Without it (a bridge started by hand), all of them.
std::size_t readers_in_graph(const std::vector<std::string>& readers, const char* graph);

}  // namespace pogo::mocap_bridge
