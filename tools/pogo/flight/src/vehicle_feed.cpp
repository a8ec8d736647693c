#include "pogo/flight/vehicle_feed.hpp"

#include <algorithm>

#include "pogo/graph/attitude.hpp"

namespace pogo::flight {
using graph::body_up_cosine;

const char* source_name(Source s) { return s == Source::kTruth ? "the emulator's truth" : "the vehicle's telemetry"; }

VehicleFeed::VehicleFeed(graph::VehicleId vehicle, Source source, const crazyflie::ThrustCurve& curve,
                         const model::RotorPowerParams& power)
    : vehicle_(vehicle), source_(source), energy_(curve, power) {}

std::optional<FlightSample> VehicleFeed::on_truth(const graph::EmulatorTruth& t) {
  if (t.vehicle_id != vehicle_ || source_ != Source::kTruth) return std::nullopt;
  FlightSample s;
  s.t_s = 1e-9 * static_cast<double>(t.stamp_ns);
  s.r_m = t.position_m;
  s.v_mps = t.velocity_mps;
  s.body_up = body_up_cosine(t.attitude);
  s.tilt_rate_radps = t.angular_velocity_radps.head<2>().norm();
  s.motors_off = std::all_of(t.rotor_force_n.begin(), t.rotor_force_n.end(), [](double f) { return f < 1e-9; });
  s.energy = {s.t_s, t.energy_sum_newton_s, t.energy_norm_newton_s, t.energy_j};
  if (telemetry_) s.telemetry_energy = energy_.reading();
  s.touchdowns = static_cast<int>(t.touchdowns);
  s.hard_stops = static_cast<int>(t.hard_stops);
  return s;
}

std::optional<FlightSample> VehicleFeed::on_state(const graph::VehicleState& st) {
  if (st.vehicle_id != vehicle_) return std::nullopt;
  if (st.validity != graph::StateValidity::kValid && st.validity != graph::StateValidity::kPredicting) return std::nullopt;
  state_body_up_ = body_up_cosine(st.attitude);
  if (source_ != Source::kVehicle) return std::nullopt;
  FlightSample s;
  s.t_s = 1e-9 * static_cast<double>(st.time.stamp_ns);
  s.r_m = st.position_m;
  s.v_mps = st.velocity_mps;
  s.body_up = body_up_cosine(st.attitude);
  s.tilt_rate_radps = st.angular_velocity_radps.head<2>().norm();
  // A vehicle that logs no motors (has_motors false) says nothing of them: never taken as stopped.
  s.motors_off = telemetry_ && telemetry_->has_motors &&
                 std::all_of(telemetry_->motor_pwm.begin(), telemetry_->motor_pwm.end(), [](auto p) { return p == 0; });
  s.energy = energy_.reading();
  if (telemetry_) s.telemetry_energy = s.energy;
  return s;
}

void VehicleFeed::on_telemetry(const graph::RadioTelemetry& t) {
  if (t.vehicle_id != vehicle_) return;
  energy_.add(t);
  if (telemetry_ && t.stamp_ns <= telemetry_->stamp_ns) return;
  telemetry_ = t;
  if (!t.has_vbat) return;  // a firmware without the power manager: no battery reading (not 0 V)
  battery_.last_v = t.vbat_v;
  battery_.state = t.has_power_state ? t.power_state : graph::PowerState::kBattery;
  ++battery_.readings;
  if (std::any_of(t.motor_pwm.begin(), t.motor_pwm.end(), [](auto p) { return p > 0; })) {
    battery_.min_loaded_v = std::min(battery_.min_loaded_v, t.vbat_v);
  } else {
    battery_.rest_v = t.vbat_v;
  }
}

}  // namespace pogo::flight
