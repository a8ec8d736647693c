#pragma once
// A collective thrust in newtons to the legacy setpoint's thrust field, through the Crazyflie's
// measured motor curve (pogo/crazyflie/thrust_curve.hpp).

#include <cstdint>

#include "pogo/crazyflie/thrust_curve.hpp"

namespace pogo::radio_bridge {

using crazyflie::kNewtonsPerGram;
using crazyflie::ThrustCurve;
using crazyflie::ThrustCurveParams;
/// The collective thrust is shared equally: the attitude loop's differential is onboard and small.
inline constexpr int kMotors = 4;

/// The floor the original lab code relied on: a commanded thrust at or below the BHC's descend epsilon is
/// sent as the firmware's minimum useful PWM rather than through the curve, so "descend" idles the
/// motors (they keep spinning for the rebound) instead of cutting them.
struct ThrustFloor {
  double thrust_n = 0.0326;
  double pwm = 10000;
};

struct LegacyThrust {
  float pwm = 0;         ///< a whole number in floor.pwm..kRpytMaxThrust
  bool floored = false;  ///< at or below the floor thrust
  bool clamped = false;  ///< above what kRpytMaxThrust gives: sent as kRpytMaxThrust
};

/// The legacy setpoint thrust for a collective thrust (finite, non-negative).
LegacyThrust legacy_thrust(const ThrustCurve& curve, const ThrustFloor& floor, double collective_n);

}  // namespace pogo::radio_bridge
