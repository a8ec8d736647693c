#pragma once
// What a flight tool (pogo mission, pogo experiment) sees of one vehicle, from either of two sources:
//   truth    the emulator's ground truth (pogo/emulator/truth): position, the rotor forces' meters, touchdowns and
//            hard stops as the plant counts them. Only on the emulator.
//   vehicle  what a lab has: the estimated state (pogo/state) for position, the vehicle's own motor PWM
//            (pogo/radio/telemetry) through the thrust curve into the same meters (TelemetryEnergy). Touchdowns and
//            hard stops are not known.
// Telemetry is always metered when it comes, so on the emulator the truth run carries the telemetry's energy beside
// it and the two can be compared. The battery's readings are kept for the flight's summary. Pure: no DDS, no clock.

#include <Eigen/Core>
#include <limits>
#include <optional>

#include "pogo/graph/samples.hpp"
#include "pogo/report/flight_summary.hpp"
#include "pogo/report/telemetry_energy.hpp"

namespace pogo::flight {

enum class Source { kTruth, kVehicle };
const char* source_name(Source s);

struct FlightSample {
  double t_s = 0.0;               ///< the sample's stamp [s, graph clock]
  Eigen::Vector3d r_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_mps = Eigen::Vector3d::Zero();
  double body_up = 1.0;           ///< cosine of the body axis' angle from up
  double tilt_rate_radps = 0.0;   ///< how fast the body axis turns (the body rate about its x and y axes)
  bool motors_off = true;         ///< truth: every rotor force 0; vehicle: every motor PWM 0 (no telemetry: unknown, false)
  report::EnergyReading energy;   ///< from the source
  std::optional<report::EnergyReading> telemetry_energy;  ///< the telemetry's meters at this sample, when it comes
  int touchdowns = -1;            ///< truth only; -1 not known
  int hard_stops = -1;
};

/// The battery as the vehicle reported it (pm.vbat, pm.state).
struct BatteryRecord {
  std::optional<double> last_v;                           ///< the newest reading
  std::optional<double> rest_v;                           ///< the newest reading with every motor off (no sag)
  double min_loaded_v = std::numeric_limits<double>::infinity();  ///< lowest reading with a motor running
  graph::PowerState state = graph::PowerState::kBattery;
  std::uint64_t readings = 0;
};

class VehicleFeed {
 public:
  VehicleFeed(graph::VehicleId vehicle, Source source, const crazyflie::ThrustCurve& curve,
              const model::RotorPowerParams& power);

  /// A sample of the source's trigger (truth, or state): nullopt for another vehicle or the other source.
  std::optional<FlightSample> on_truth(const graph::EmulatorTruth& t);
  std::optional<FlightSample> on_state(const graph::VehicleState& s);
  /// Telemetry of any vehicle (others are ignored): metered, and the battery recorded.
  void on_telemetry(const graph::RadioTelemetry& t);

  Source source() const { return source_; }
  const BatteryRecord& battery() const { return battery_; }
  /// The lowest reading under load starts again (a new flight).
  void restart_battery_min() { battery_.min_loaded_v = std::numeric_limits<double>::infinity(); }
  bool has_telemetry() const { return telemetry_.has_value(); }
  const report::TelemetryEnergy& telemetry_energy() const { return energy_; }
  /// The body axis (cosine from up) of the vehicle's latest state the controller flies on (valid or predicted),
  /// whatever the source: a take-off waits for the states to show what the truth shows (a reset vehicle is upright
  /// in the truth a frame before the estimator's prediction over the reset's gap ends).
  std::optional<double> state_body_up() const { return state_body_up_; }

 private:
  graph::VehicleId vehicle_;
  Source source_;
  report::TelemetryEnergy energy_;
  std::optional<graph::RadioTelemetry> telemetry_;
  BatteryRecord battery_;
  std::optional<double> state_body_up_;
};

}  // namespace pogo::flight
