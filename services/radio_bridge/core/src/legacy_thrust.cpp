#include "pogo/radio_bridge/legacy_thrust.hpp"

#include <algorithm>
#include <cmath>

#include "pogo/crtp/commander.hpp"

namespace pogo::radio_bridge {

LegacyThrust legacy_thrust(const ThrustCurve& curve, const ThrustFloor& floor, double collective_n) {
  LegacyThrust out;
  if (collective_n <= floor.thrust_n) {
    out.pwm = static_cast<float>(floor.pwm);
    out.floored = true;
    return out;
  }
  const double per_motor_g = collective_n / kMotors / kNewtonsPerGram;
  const double pwm = std::round(std::max(floor.pwm, curve.pwm(per_motor_g)));
  if (pwm > crtp::kRpytMaxThrust) {
    out.pwm = crtp::kRpytMaxThrust;
    out.clamped = true;
    return out;
  }
  out.pwm = static_cast<float>(pwm);
  return out;
}

}  // namespace pogo::radio_bridge
