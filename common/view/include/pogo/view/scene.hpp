#pragma once
// The graph as Foxglove's 3-D panel draws it, from the graph's own samples: a frame per vehicle (world to
// vehicle/N, from its state), and a scene per vehicle (its body, its pogo stick at its current length, the goal in
// force with its height, a short trail), and the services' log lines for the Log panel. Shared by the live view (pogo-foxglove-bridge) and the recorder, so a
// recording opens in the 3-D panel as the live graph shows. Pure: no DDS, no clock; time is the states' stamps.
//
// The stick's length is what the controller infers contact from: the centre of mass's height over the stick's
// direction, z / (b3 . e3), at most its free length (in the air) and at least its length at the stop.

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "pogo/foxglove/msg.hpp"
#include "pogo/graph/samples.hpp"
#include "pogo/view/view_params.hpp"

namespace pogo::view {

/// A derived channel: its topic and Foxglove schema.
struct ViewChannel {
  std::string_view topic;
  const foxglove::msg::Schema* schema;
};

inline constexpr std::string_view kTransformsTopic = "pogo/view/transforms";  ///< foxglove::FrameTransforms
inline constexpr std::string_view kSceneTopic = "pogo/view/scene";            ///< foxglove::SceneUpdate
inline constexpr std::string_view kLogTopic = "pogo/view/log";                ///< foxglove::Log

/// The derived channels, and which graph topic each is made from.
struct ViewChannelSource {
  ViewChannel channel;
  std::string_view source_topic;
};
std::span<const ViewChannelSource> view_channels();

/// One message of a derived channel: CDR bytes (header first), stamped with the source sample's stamp; instance
/// names the vehicle (or service) it is of, for per-instance rate limits.
struct ViewMessage {
  std::string_view topic;
  std::int64_t stamp_ns = 0;
  std::vector<std::uint8_t> cdr;
  std::string instance;
};

/// A service's log line as the Log panel shows it (name: the process), on kLogTopic, stamped when it was logged.
ViewMessage log_line(const graph::ServiceLog& line);

/// The frame a vehicle's body is drawn in: "vehicle/N".
std::string vehicle_frame(std::uint16_t vehicle_id);

/// The stick's length for a state (see the file comment), m.
double stick_length_m(const graph::VehicleState& s, const ViewParams& p);

class SceneBuilder {
 public:
  /// Throws std::invalid_argument when the params are not valid (ViewParams::validate).
  explicit SceneBuilder(ViewParams params);

  /// The goal in force for its vehicle: drawn with the vehicle's next scenes.
  void on_goal(const graph::Goal& goal);
  /// The vehicle's transform, and its scene when scene_rate_hz allows (the first state, then at most one per interval).
  /// A state older than the vehicle's last (a replay restarted) starts it again: its trail cleared, its scene drawn.
  std::vector<ViewMessage> on_state(const graph::VehicleState& state);

  /// The scene of one vehicle as it is sent (for tests and the recorder's checks).
  foxglove::msg::SceneUpdate scene(const graph::VehicleState& state) const;

 private:
  struct Track {
    std::deque<std::pair<std::int64_t, Eigen::Vector3d>> trail;  ///< (stamp, position), oldest first
    std::optional<graph::Goal> goal;
    std::optional<std::int64_t> last_scene_ns;
  };
  ViewParams p_;
  std::map<std::uint16_t, Track> tracks_;
};

}  // namespace pogo::view
