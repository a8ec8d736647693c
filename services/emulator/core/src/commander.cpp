#include "pogo/emulator/commander.hpp"

#include <cmath>

namespace pogo::emulator {
namespace {

constexpr double kMaxTiltDeg = 90.0;
constexpr double kMaxYawRateDps = 2000.0;
constexpr double kRadPerDeg = M_PI / 180.0;

bool within(float v, double limit) { return std::abs(static_cast<double>(v)) < limit; }  // false for NaN

}  // namespace

bool Commander::rpyt(const crtp::RpytSetpoint& s, StampNs t_ns) {
  if (!within(s.roll_deg, kMaxTiltDeg) || !within(s.pitch_deg, kMaxTiltDeg) ||
      !(std::abs(static_cast<double>(s.yaw_rate_dps)) <= kMaxYawRateDps) || !std::isfinite(s.thrust)) {
    return false;
  }
  if (priority_ == Priority::kDisabled) lock_.relock();
  setpoint_.roll_rad = s.roll_deg * kRadPerDeg;
  setpoint_.pitch_rad = s.pitch_deg * kRadPerDeg;
  // The firmware's legacy handler negates the yaw rate (attitudeRate.yaw = -values->yaw), so the
  // wire's positive yaw rate turns the vehicle clockwise seen from above.
  setpoint_.yaw_rate_radps = -s.yaw_rate_dps * kRadPerDeg;
  setpoint_.thrust_pwm = lock_.apply(s.thrust);
  stamp_ns_ = t_ns;
  priority_ = Priority::kCrtp;
  return true;
}

void Commander::stop(StampNs t_ns) {
  setpoint_ = AttitudeCommand{};
  stamp_ns_ = t_ns;
  priority_ = Priority::kCrtp;
}

void Commander::notify_stop() { priority_ = Priority::kLowest; }

}  // namespace pogo::emulator
