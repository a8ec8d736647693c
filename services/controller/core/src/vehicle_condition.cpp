#include "pogo/controller/vehicle_condition.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "pogo/config/validated.hpp"
#include "pogo/graph/attitude.hpp"

namespace pogo::controller {
namespace {

// supervisor.info: bit i answers the supervisor's query i + 1 (crtp supervisor.hpp).
constexpr std::uint16_t kCanBeArmed = 1u << 0, kCanFly = 1u << 3, kLocked = 1u << 6, kCrashed = 1u << 7;

std::string hex(std::uint16_t bits) {
  char b[16];
  std::snprintf(b, sizeof(b), "0x%04X", bits);
  return b;
}

}  // namespace

void TakeoffParams::validate() const {
  if (!(max_tilt_rad > 0.0 && max_tilt_rad < M_PI / 2)) throw std::invalid_argument("takeoff.max_tilt_rad must be in (0, pi/2)");
  if (!(max_age_s > 0.0 && max_age_s <= 10.0)) throw std::invalid_argument("takeoff.max_age_s must be in (0, 10] s");
  if (!(liftoff_within_s >= 0.5 && liftoff_within_s <= 30.0)) throw std::invalid_argument("takeoff.liftoff_within_s must be in [0.5, 30] s");
  if (!(liftoff_rise_m > 0.0 && liftoff_rise_m <= 0.5)) throw std::invalid_argument("takeoff.liftoff_rise_m must be in (0, 0.5] m");
}

VehicleCondition::VehicleCondition(const TakeoffParams& p) : p_(config::validated(p)), max_age_ns_(graph::to_ns(p_.max_age_s)) {}

void VehicleCondition::on_telemetry(const graph::RadioTelemetry& t, graph::StampNs now_ns) {
  telemetry_ = t;
  arrived_ns_ = now_ns;
}

void VehicleCondition::on_state(const graph::VehicleState& s, graph::StampNs now_ns) {
  const double up = graph::body_up_cosine(s.attitude.normalized());
  if (upright(up) && !(up_cosine_ && upright(*up_cosine_))) righted_ns_ = now_ns;
  up_cosine_ = up;
}

bool VehicleCondition::upright(double up_cosine) const { return up_cosine >= std::cos(p_.max_tilt_rad); }

bool VehicleCondition::fresh(graph::StampNs now_ns) const {
  return telemetry_ && graph::diff_ns(now_ns, arrived_ns_) <= max_age_ns_ && graph::diff_ns(arrived_ns_, righted_ns_) >= 0;
}

std::string VehicleCondition::takeoff_refusal(graph::StampNs now_ns) const {
  if (up_cosine_ && !upright(*up_cosine_)) {
    char b[200];
    std::snprintf(b, sizeof(b), "the vehicle lies on its side (%.0f deg from upright, beyond takeoff.max_tilt_rad %.2f): set it upright "
                                "on its stand (on the emulator: pogo emulator reset)",
                  graph::tilt_deg(*up_cosine_), p_.max_tilt_rad);
    return b;
  }
  if (!fresh(now_ns)) return {};
  const graph::RadioTelemetry& t = *telemetry_;
  if (t.has_supervisor_info) {
    const std::uint16_t bits = t.supervisor_info;
    if (bits & kLocked) {
      return "the vehicle's firmware has locked it (supervisor.info " + hex(bits) + ": an emergency stop, its setpoint watchdog's "
             "shut-off in flight, or a disarm in flight): power-cycle it (on the emulator: pogo emulator reset)";
    }
    if (bits & kCrashed) {
      return "the vehicle's firmware reports a crash (supervisor.info " + hex(bits) + ": it tumbled): set it upright and power-cycle it";
    }
    if (!(bits & kCanFly) && !(bits & kCanBeArmed)) {
      return "the vehicle's firmware does not let it fly (supervisor.info " + hex(bits) + ": its pre-flight checks not passed, "
             "tilted or disarmed): set it upright and level";
    }
  }
  if (t.has_sys_flags && t.is_tumbled) return "the vehicle reports itself tumbled (sys.isTumbled): set it upright on its stand";
  return {};
}

std::string VehicleCondition::motors_report(graph::StampNs now_ns) const {
  if (!fresh(now_ns)) return {};
  const graph::RadioTelemetry& t = *telemetry_;
  std::string out;
  if (t.has_motors) {
    char b[96];
    std::snprintf(b, sizeof(b), "motor PWM %u %u %u %u", t.motor_pwm[0], t.motor_pwm[1], t.motor_pwm[2], t.motor_pwm[3]);
    out = b;
  }
  if (t.has_supervisor_info) out += (out.empty() ? "" : ", ") + std::string("supervisor.info ") + hex(t.supervisor_info);
  return out;
}

}  // namespace pogo::controller
