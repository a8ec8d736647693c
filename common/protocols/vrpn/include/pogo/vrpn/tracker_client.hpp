#pragma once
// A VRPN tracker client (what vrpn_Tracker_Remote does for "cf1@tcp://host:3883"): connects over TCP,
// learns the server's ids for its trackers and for "vrpn_Tracker Pos_Quat" from the descriptions the
// server sends, and turns Pos_Quat reports into poses keyed by vehicle id.
//
// It never reads a clock: the caller passes the time that stamps the client's own messages, and
// poll() waits at most its timeout. It connects directly over TCP, as VRPN's "tcp://" clients do, so
// there is no UDP channel and no callback connection from the server.

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "pogo/protocols/sockets.hpp"
#include "pogo/vrpn/connection.hpp"
#include "pogo/vrpn/wire.hpp"

namespace pogo::vrpn {

/// Routes one sensor of one tracker to a vehicle. tracker is the device name, "cf1" or "cf1@host";
/// the part before '@' is what the server announces. Motive streams each rigid body as its own
/// tracker with sensor 0.
struct TrackerBinding {
  std::string tracker;
  std::int32_t sensor = 0;
  std::uint32_t vehicle_id = 0;
};

struct ClientConfig {
  proto::Endpoint server{"127.0.0.1", kDefaultPort};
  std::vector<TrackerBinding> bindings;
  int connect_timeout_ms = 2000;  ///< TCP connect and the cookie exchange, each
};

struct Pose {
  std::uint32_t vehicle_id = 0;
  std::array<double, 3> position_m{};
  std::array<double, 4> quat_xyzw{0.0, 0.0, 0.0, 1.0};
  TimeVal server_time;  ///< the report's timestamp, on the server's clock
  bool operator==(const Pose&) const = default;
};

/// Things that are not errors but that someone debugging a setup wants to see.
struct ClientStats {
  std::uint64_t messages = 0;        ///< every framed message received
  std::uint64_t poses = 0;           ///< Pos_Quat reports returned as poses
  std::uint64_t unknown_sender = 0;  ///< Pos_Quat from a tracker we do not track (or not yet described)
  std::uint64_t unknown_sensor = 0;  ///< Pos_Quat from a tracked tracker, sensor without a binding
  std::uint64_t bad_pos_quat = 0;    ///< Pos_Quat with a malformed or non-finite body, dropped
  std::uint64_t other = 0;           ///< other user types (velocity, ping, ...) and ignored system messages
};

class TrackerClient {
 public:
  /// Checks the bindings (kBadValue for none, a duplicate (tracker, sensor) or a bad name), connects,
  /// exchanges cookies (kBadVersion for an incompatible server) and describes our senders and types,
  /// stamped now.
  static Result<TrackerClient> connect(const ClientConfig& config, TimeVal now);

  /// Waits up to timeout_ms and returns the poses that arrived, possibly none (a timeout is not an
  /// error). kClosed when the connection is lost, and any error means this client is finished:
  /// make a new one to reconnect.
  Result<std::vector<Pose>> poll(int timeout_ms);

  const ClientStats& stats() const { return stats_; }
  /// True once the server has described both the Pos_Quat type and this tracker.
  bool tracker_announced(std::string_view tracker) const;

 private:
  using Route = std::pair<std::size_t, std::int32_t>;  // (tracker index, sensor)

  TrackerClient(Connection c, std::vector<std::string> trackers, std::map<Route, std::uint32_t> routes)
      : connection_(std::move(c)), trackers_(std::move(trackers)), routes_(std::move(routes)) {}
  Status handle_system(const Message& m);
  void handle_pos_quat(const Message& m, std::vector<Pose>& out);

  Connection connection_;
  std::vector<std::string> trackers_;  ///< service names; our sender id for trackers_[i] is i + 1
  std::map<Route, std::uint32_t> routes_;
  std::unordered_map<std::int32_t, std::size_t> remote_trackers_;  ///< server sender id -> tracker index
  std::int32_t remote_pos_quat_type_ = -1;                          ///< -1 until described
  ClientStats stats_;
};

}  // namespace pogo::vrpn
