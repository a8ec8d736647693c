#pragma once
// One vehicle's flight through a running graph, for the tools that fly (pogo mission, pogo experiment): goals asked
// for and acknowledged, the vehicle's samples from the emulator's truth or from the vehicle itself (vehicle_feed.hpp),
// the drops the controller starts, the radio's latencies, and the graph watched: a service whose heartbeat stops,
// a source that stalls, a goal in force that is not ours (an e-stop, the controller's own battery landing), a stop the
// controller makes on its own in flight (a safe level run out) end the flight at once with the reason (FlightEnded), so
// the tool can report what it measured.

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "pogo/dds/endpoints.hpp"
#include "pogo/dds/topics.hpp"
#include "pogo/dds/trigger.hpp"
#include "pogo/flight/session_inputs.hpp"
#include "pogo/flight/stall_watch.hpp"
#include "pogo/flight/vehicle_feed.hpp"
#include "pogo/report/landing_meter.hpp"
#include "pogo/report/flight_summary.hpp"
#include "pogo/requests/request_client.hpp"

namespace pogo::flight {

/// The flight cannot go on: the graph, the controller or an operator ended it. what() says why.
class FlightEnded : public std::runtime_error {
 public:
  enum class Graph { kAlive, kDead };
  explicit FlightEnded(const std::string& why, Graph graph = Graph::kAlive) : std::runtime_error(why), graph_(graph) {}
  /// kDead: a service or the vehicle's samples fell silent; nobody would answer a landing (the graph's own safety
  /// rules land the vehicle, and the firmware's watchdog levels it and then locks it with its motors off).
  Graph graph() const { return graph_; }

 private:
  Graph graph_;
};

struct SessionOptions {
  int vehicle = 1;
  std::optional<Source> source;  ///< nullopt: the truth when the emulator's comes within kChooseSourceS, else the vehicle
  double timeout_s = 120.0;      ///< the whole session
  double stall_s = 1.0;          ///< the source silent this long: the graph died or stalled (heartbeats: + 1.5 s)
  crazyflie::ThrustCurve curve;
  model::RotorPowerParams power;
  std::string tool = "pogo";
};

class FlightSession {
 public:
  static constexpr double kChooseSourceS = 3.0;
  static constexpr double kTelemetryWaitS = 10.0;

  /// Reads the topics itself (ReaderInputs).
  FlightSession(dds::Participant& p, const SessionOptions& o);
  /// Takes its samples from `inputs` (a fleet's dispatcher, fleet_inputs.hpp), which must outlive the session.
  FlightSession(dds::Participant& p, SessionInputs& inputs, const SessionOptions& o);

  /// Waits for the first sample (choosing the source) and, when the vehicle reports a battery, for its first
  /// reading; the vehicle source needs its telemetry (its energy comes from it).
  void start();
  /// The vehicle must be upright to take off. One on its side (a landed pogo stick tips over once its motors stop) is
  /// reset by the emulator when one answers; in a lab the operator is asked to set it upright, and waited for up to
  /// wait_upright_s (0: an error at once).
  void make_ready(double wait_upright_s = 0.0);
  /// Asks for the goal at `at_m` and waits for the controller to take it; FlightEnded with its reason when not. A
  /// take-off refused for want of the controller's first battery reading (its telemetry can match a moment after
  /// ours) is asked again for as long as start() waits for telemetry.
  void goal(graph::GoalMode mode, const Eigen::Vector3d& at_m);
  /// The next sample of the vehicle; FlightEnded on shutdown, timeout, a dead graph or a goal not ours.
  const FlightSample& next();
  /// Samples for duration_s (the side topics, battery readings among them, keep coming); the last one.
  FlightSample run_for(double duration_s);
  /// Takes off to (or hovers at) `goal_m` and samples until the hover has settled (flight_summary.hpp's rule); the
  /// first sample after it.
  FlightSample settle_in_hover(const Eigen::Vector3d& goal_m);
  /// Asks for bouncing at `goal_m` and samples until the controller starts the first drop; that sample (a bounce
  /// window of whole cycles starts there).
  FlightSample bounce_from_first_drop(const Eigen::Vector3d& goal_m);
  /// Lands (on the vehicle's stand when the controller knows one, else at `at_m`'s x and y) and samples until the
  /// vehicle is down with its motors off and at rest: how the landing ended (nullopt: down but never at rest within
  /// within_s). Throws FlightEnded when it is not down by then.
  std::optional<report::LandingOutcome> land(const Eigen::Vector3d& at_m, double within_s);
  /// On the way out of a flight that ended early (a failure, a signal): asks for a landing at the last x, y, even
  /// during shutdown, unless an e-stop or the controller's own landing already holds the vehicle or the graph is dead.
  /// Never throws; returns what happened, for the operator.
  std::string land_after_failure(const FlightEnded& why);

  Source source() const { return feed_->source(); }
  const VehicleFeed& feed() const { return *feed_; }
  void restart_battery_min() { feed_->restart_battery_min(); }
  int drops() const { return drops_.drops(); }
  const std::vector<std::uint32_t>& latencies() const { return latency_us_; }
  void clear_latencies() { latency_us_.clear(); }
  double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

 private:
  bool poll(double wait_s);
  /// The sample's body axis and the states' within 30 degrees of up.
  bool upright(const FlightSample& s) const;
  void drain_side_topics(const InputBatch& b);
  void check_graph_alive(const InputBatch& b);

  SessionOptions o_;
  dds::Participant& participant_;
  std::unique_ptr<SessionInputs> own_inputs_;  ///< when the session reads the topics itself
  SessionInputs& inputs_;
  cli::GoalRequester goals_;
  std::optional<VehicleFeed> feed_;
  bool taken_over_ = false;                    ///< an e-stop or the controller's own landing holds the vehicle
  bool flight_expected_ = false;               ///< a hover or bounce goal of ours is in force
  bool flown_ = false;                         ///< the controller has sent kFly since that goal
  std::set<std::uint64_t> ours_;               ///< the goals we asked for (their goals in force are expected)
  StallWatch stall_;
  FlightSample last_{};
  bool have_ = false;
  report::DropCounter drops_;
  std::vector<std::uint32_t> latency_us_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

/// The x, y, z goal of a flight at `height_m` above the spot `at_m`.
inline Eigen::Vector3d goal_point(const std::vector<double>& at_m, double height_m) { return {at_m.at(0), at_m.at(1), height_m}; }

}  // namespace pogo::flight
