#pragma once
// The measured Crazyflie 2.1 thrust curve (facts.md section 3): per-motor force in grams at legacy PWM p,
//   grams(p) = a p^2 + b p + c,
// and its inverse, which turns a collective thrust in newtons into the legacy setpoint's thrust field.

#include <cstdint>

namespace pogo::radio_bridge {

/// The curve measured grams-force, so it converts to newtons with standard gravity, not the local one.
inline constexpr double kNewtonsPerGram = 9.80665e-3;
/// The collective thrust is shared equally: the attitude loop's differential is onboard and small.
inline constexpr int kMotors = 4;

struct ThrustCurveParams {
  double grams_per_pwm2 = 1.71479058e-9;  ///< a
  double grams_per_pwm = 8.80284482e-5;   ///< b
  double offset_g = -0.221152097;         ///< c
};

class ThrustCurve {
 public:
  static constexpr double kPwmMax = 65535;

  /// Throws std::invalid_argument unless the coefficients are finite and the curve rises over 0..kPwmMax.
  explicit ThrustCurve(const ThrustCurveParams& params);

  double grams(double pwm) const;
  /// The PWM on the rising branch that gives this per-motor force: 0 at or below grams(0), kPwmMax
  /// where the curve never gets there.
  double pwm(double grams) const;

  const ThrustCurveParams& params() const { return p_; }

 private:
  ThrustCurveParams p_;
};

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
