#pragma once
// Which graph a process belongs to, for the state it leaves on disk (the controller's goal store, a discovery
// server's database): two graphs on one host, in separate network namespaces or one after another, must never
// take up each other's state. A graph is its DDS domain, the run of pogo launch that started it (POGO_GRAPH_ID,
// set for every process it starts and kept across its restarts) and the network namespace it runs in.

#include <cstdint>
#include <string>
#include <string_view>

namespace pogo::config {

struct GraphIdentity {
  int domain = 0;
  std::string graph_id;     ///< $POGO_GRAPH_ID; empty for a process started by hand
  std::uint64_t netns = 0;  ///< inode of the process's network namespace (/proc/self/ns/net); 0 when unreadable

  /// File-name-safe and unique per identity: "domain-87-netns-4026531840-graph-emulator-5f0c9a1e2b3d4c6f".
  std::string key() const;
  /// For logs: "domain 87, graph emulator-5f0c9a1e2b3d4c6f, network namespace 4026531840".
  std::string describe() const;
  bool operator==(const GraphIdentity&) const = default;
};

/// Throws std::invalid_argument naming POGO_GRAPH_ID unless `id` is 1-80 characters of A-Z a-z 0-9 . _ -.
void validate_graph_id(std::string_view id);

/// This process's identity in `domain`: $POGO_GRAPH_ID (validated) and its network namespace.
GraphIdentity this_graph(int domain);

/// A new graph id for a run of the graph named `graph`: the name (its unsafe characters as '_') and 64 random bits.
std::string new_graph_id(std::string_view graph);

}  // namespace pogo::config
