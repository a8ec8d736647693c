#include "pogo/crazyflie/thrust_curve.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pogo::crazyflie {

ThrustCurve::ThrustCurve(const ThrustCurveParams& params) : p_(params) {
  if (!std::isfinite(p_.grams_per_pwm2) || !std::isfinite(p_.grams_per_pwm) || !std::isfinite(p_.offset_g)) {
    throw std::invalid_argument("thrust_curve: coefficients must be finite");
  }
  // The slope is linear in p, so checking both ends covers the range.
  const double slope_at_0 = p_.grams_per_pwm;
  const double slope_at_max = p_.grams_per_pwm + 2.0 * p_.grams_per_pwm2 * kPwmMax;
  if (!(slope_at_0 > 0.0) || !(slope_at_max > 0.0) || !(grams(kPwmMax) > 0.0)) {
    throw std::invalid_argument("thrust_curve: the force must rise with PWM over 0..65535 and end positive");
  }
}

double ThrustCurve::grams(double pwm) const {
  return (p_.grams_per_pwm2 * pwm + p_.grams_per_pwm) * pwm + p_.offset_g;
}

double ThrustCurve::pwm(double grams_wanted) const {
  const double c = p_.offset_g - grams_wanted;
  if (c >= 0.0) return 0.0;
  const double a = p_.grams_per_pwm2;
  const double b = p_.grams_per_pwm;
  const double discriminant = b * b - 4.0 * a * c;
  if (discriminant < 0.0) return kPwmMax;  // a falling parabola that peaks below this force
  // The root on the rising branch, in the form without cancellation (b > 0, c < 0); it also holds for a = 0.
  return std::min(kPwmMax, -2.0 * c / (b + std::sqrt(discriminant)));
}

double ThrustCurve::motor_thrust_n(double pwm_value) const {
  const double p = std::clamp(std::isfinite(pwm_value) ? pwm_value : 0.0, 0.0, kPwmMax);
  return std::max(0.0, grams(p)) * kNewtonsPerGram;
}

double ThrustCurve::motor_pwm_for(double thrust_n) const {
  if (!(thrust_n > 0.0)) return 0.0;  // also NaN: no thrust is the safe answer
  return pwm(thrust_n / kNewtonsPerGram);
}

}  // namespace pogo::crazyflie
