#pragma once
// Parameters of the live view's bridge (deploy/foxglove_bridge.yaml): where it listens and what each client may cost.
// Every key is required; a missing, unknown or out-of-range key is a config::ParamError naming file and key.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "pogo/config/param_file.hpp"
#include "pogo/foxglove_bridge/goal_desk.hpp"
#include "pogo/foxglove_bridge/hub.hpp"
#include "pogo/view/view_params.hpp"

namespace pogo::foxglove_bridge {

struct BridgeParams {
  std::string address;  ///< the IPv4 address the server listens on (127.0.0.1: this host's browsers only)
  std::uint16_t port = 8765;
  /// name, queue_bytes, drop_notice_interval_ns, max_clients; the service adds the session id and metadata.
  HubParams hub;
  /// clients.rate_limits_hz: the most samples a second of each instance of a topic go to the clients.
  std::vector<std::pair<std::string, double>> rate_limits_hz;
  /// view: what the derived channels (the 3-D panel's frames and scenes) draw.
  view::ViewParams view;
  /// control: goals and e-stops from the view (off unless enabled).
  ControlParams control;
};

/// Reads `server:`, `clients:`, `view:` and `control:` of the file's root section; a rate limit for a topic not in known_topics (the
/// graph's and the derived channels') is an error naming it.
BridgeParams load_bridge_params(config::Section root, const std::vector<std::string>& known_topics);

}  // namespace pogo::foxglove_bridge
