#pragma once
// Whether the vehicle can take off at all, from how it lies and what it reports of itself. Pure: the time is the
// argument now_ns, this process's clock; a report's age is how long ago it arrived.
//
//   tilt       the latest usable state's body axis more than max_tilt_rad from up: the vehicle lies on its side (a
//              stopped pogo stick falls to 87-90 degrees) and its motors would throw it along the floor
//   telemetry  (pogo/radio/telemetry, no older than max_age_s) its supervisor reports it locked (an emergency stop, its
//              setpoint watchdog's shut-off in flight, a disarm in flight: only a power cycle frees it), crashed, or
//              not allowed to fly and not armable; or its sys.isTumbled is set
// Each refusal says why and what to do. A vehicle without telemetry (a graph without it) is judged by its tilt alone;
// the liftoff watch (FlightController) catches what none of these tell. A report that arrived before the states last
// showed the vehicle coming upright says nothing either: it describes the pose that is gone (a vehicle set upright,
// or reset and power-cycled, is judged by the reports after it; pogo mission resets and takes off at once, and the
// last report before the reset said crashed).

#include <optional>
#include <string>

#include "pogo/graph/samples.hpp"
#include "pogo/graph/stamps.hpp"

namespace pogo::controller {

struct TakeoffParams {
  double max_tilt_rad = 1.05;    ///< about 60 degrees
  double max_age_s = 0.3;        ///< a report older than this says nothing (a power-cycled vehicle's last one, say)
  double liftoff_within_s = 3.0; ///< a take-off that has not risen liftoff_rise_m by then failed (FlightController)
  double liftoff_rise_m = 0.03;
  void validate() const;         ///< std::invalid_argument naming takeoff.<key>
};

class VehicleCondition {
 public:
  explicit VehicleCondition(const TakeoffParams& p);

  void on_telemetry(const graph::RadioTelemetry& t, graph::StampNs now_ns);
  /// A state the controller flies on (usable), arrived at now_ns.
  void on_state(const graph::VehicleState& s, graph::StampNs now_ns);

  /// Why a take-off at now_ns cannot fly, with what to do, or empty.
  std::string takeoff_refusal(graph::StampNs now_ns) const;
  /// What the vehicle's telemetry says of its motors and supervisor now, for a take-off that did not lift; empty
  /// without a fresh report.
  std::string motors_report(graph::StampNs now_ns) const;

 private:
  bool fresh(graph::StampNs now_ns) const;
  bool upright(double up_cosine) const;

  TakeoffParams p_;
  std::int64_t max_age_ns_;
  std::optional<double> up_cosine_;  ///< of the latest usable state's body z axis
  graph::StampNs righted_ns_ = 0;    ///< arrival of the first upright state after none or a tilted one
  std::optional<graph::RadioTelemetry> telemetry_;
  graph::StampNs arrived_ns_ = 0;
};

}  // namespace pogo::controller
