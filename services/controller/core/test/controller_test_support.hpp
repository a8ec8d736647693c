#pragma once
// Shared by the flight-control tests: the shipped parameters and sample builders.

#include <cstdint>

#include "pogo/config/param_file.hpp"
#include "pogo/controller/flight_controller.hpp"
#include "pogo/controller/params.hpp"

namespace pogo::controller::test {

inline constexpr graph::VehicleId kVehicle = 7;
inline constexpr std::int64_t kMs = 1'000'000;
inline constexpr std::int64_t kS = 1'000'000'000;
/// An arbitrary epoch, so that nothing passes only because stamps start at zero.
inline constexpr std::int64_t kT0 = 1'700'000'000LL * kS;

/// The shipped parameters without the clock rule (no take-off before the estimator's clock offset is measured), which
/// test_clock.cpp holds: the other tests feed no offsets.
inline Params shipped_with_battery() {
  Params p = load_params(config::ParamFile::load(POGO_DEPLOY_DIR "/controller.yaml"));
  p.clock.require_offset = false;
  return p;
}

/// The shipped parameters without the battery rules, for the tests of everything else (which feed no telemetry;
/// test_battery.cpp holds the rules themselves).
inline Params shipped() {
  Params p = shipped_with_battery();
  p.battery.enabled = false;
  return p;
}

/// A report of the test vehicle at stamp_ns carrying nothing yet.
inline graph::RadioTelemetry telemetry_at(std::int64_t stamp_ns) {
  graph::RadioTelemetry t;
  t.vehicle_id = kVehicle;
  t.stamp_ns = stamp_ns;
  return t;
}

/// What its supervisor (supervisor.info), sys.isTumbled and motors say.
inline graph::RadioTelemetry supervisor_report(std::int64_t stamp_ns, std::uint16_t supervisor_info, bool tumbled = false) {
  graph::RadioTelemetry t = telemetry_at(stamp_ns);
  t.has_supervisor_info = true;
  t.supervisor_info = supervisor_info;
  t.has_sys_flags = true;
  t.is_tumbled = tumbled;
  t.has_motors = true;
  return t;
}

inline graph::RadioTelemetry battery_at(double vbat_v, std::int64_t stamp_ns,
                                        graph::PowerState state = graph::PowerState::kBattery) {
  graph::RadioTelemetry t = telemetry_at(stamp_ns);
  t.vbat_v = vbat_v;
  t.has_vbat = true;
  t.has_power_state = true;
  t.power_state = state;
  return t;
}

inline graph::VehicleState state_at(const Eigen::Vector3d& position_m, std::int64_t stamp_ns, double yaw_rad = 0.0) {
  graph::VehicleState s;
  s.vehicle_id = kVehicle;
  s.time.stamp_ns = stamp_ns;
  s.time.mocap_stamp_ns = stamp_ns - 3 * kMs;
  s.time.mocap_frame = static_cast<std::uint32_t>((stamp_ns / (10 * kMs)) & 0xFFFFFFFF);
  s.position_m = position_m;
  s.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
  s.validity = graph::StateValidity::kValid;
  return s;
}

inline graph::Goal goal_at(const Eigen::Vector3d& position_m, graph::GoalMode mode, std::int64_t stamp_ns,
                           double yaw_rad = 0.0) {
  graph::Goal g;
  g.vehicle_id = kVehicle;
  g.stamp_ns = stamp_ns;
  g.position_m = position_m;
  g.yaw_rad = yaw_rad;
  g.mode = mode;
  return g;
}

/// The estimator's clock as the controller measured it: offset_ns ahead, over a 0.2 ms round trip.
inline graph::ClockOffset estimator_clock(std::int64_t offset_ns = 0, std::int64_t stamp_ns = kT0) {
  graph::ClockOffset o;
  o.service = std::string(graph::kControllerService);
  o.peer = std::string(graph::kEstimatorService);
  o.stamp_ns = stamp_ns;
  o.offset_ns = offset_ns;
  o.round_trip_ns = 200'000;
  o.exchanges = 8;
  return o;
}

/// Inputs arriving when they were stamped (one clock for the whole test).
inline GoalDecision arrives(FlightController& fc, const graph::Goal& g) { return fc.on_goal(g, g.stamp_ns); }
inline void arrives(FlightController& fc, const graph::RadioTelemetry& t) { fc.on_telemetry(t, t.stamp_ns); }
inline void arrives(BatteryGuard& guard, const graph::RadioTelemetry& t) { guard.on_telemetry(t, t.stamp_ns); }

}  // namespace pogo::controller::test
