#include "pogo/emulator/thrust_curve.hpp"

#include <algorithm>
#include <cmath>

namespace pogo::emulator {
namespace {

constexpr double kA = 1.71479058e-9;
constexpr double kB = 8.80284482e-5;
constexpr double kC = -0.221152097;
constexpr double kNewtonPerGram = 9.80665e-3;

}  // namespace

double motor_thrust_n(double pwm) {
  const double p = std::clamp(std::isfinite(pwm) ? pwm : 0.0, 0.0, kMaxMotorPwm);
  return std::max(0.0, (kA * p + kB) * p + kC) * kNewtonPerGram;
}

double motor_pwm_for(double thrust_n) {
  if (!(thrust_n > 0.0)) return 0.0;
  const double grams = thrust_n / kNewtonPerGram;
  const double p = (-kB + std::sqrt(kB * kB - 4.0 * kA * (kC - grams))) / (2.0 * kA);
  return std::min(p, kMaxMotorPwm);
}

}  // namespace pogo::emulator
