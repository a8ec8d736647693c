#pragma once
// The measured Crazyflie 2.1 motor curve (facts.md section 3): per-motor force in grams at PWM p,
//   grams(p) = a p^2 + b p + c,  p in 0..65535,
// and its inverse. The one copy that the emulated Crazyflie (PWM to force) and the radio bridge
// (force to the legacy setpoint's thrust) both use.

namespace pogo::crazyflie {

/// The curve measured gram-force on a scale, so it converts to newtons with standard gravity.
inline constexpr double kNewtonsPerGram = 9.80665e-3;
inline constexpr double kPwmMax = 65535.0;

struct ThrustCurveParams {
  double grams_per_pwm2 = 1.71479058e-9;  ///< a
  double grams_per_pwm = 8.80284482e-5;   ///< b
  double offset_g = -0.221152097;         ///< c
};

class ThrustCurve {
 public:
  static constexpr double kPwmMax = crazyflie::kPwmMax;

  /// Throws std::invalid_argument unless the coefficients are finite and the curve rises over 0..kPwmMax.
  explicit ThrustCurve(const ThrustCurveParams& params = {});

  /// The curve itself; negative below its zero crossing (p ~ 2460).
  double grams(double pwm) const;
  /// The PWM on the rising branch that gives this per-motor force: 0 at or below grams(0), kPwmMax
  /// where the curve never gets there.
  double pwm(double grams) const;

  /// The force a motor makes [N]: PWM clamped to 0..kPwmMax (non-finite: 0), force clamped at 0.
  double motor_thrust_n(double pwm) const;
  /// The smallest PWM giving thrust_n on the rising branch: 0 for thrust_n <= 0 or non-finite.
  double motor_pwm_for(double thrust_n) const;

  const ThrustCurveParams& params() const { return p_; }

 private:
  ThrustCurveParams p_;
};

}  // namespace pogo::crazyflie
