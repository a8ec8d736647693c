#pragma once
// The Crazyflie 2.1 motor's measured PWM -> thrust curve (facts.md section 3), per motor:
//   grams(p) = a p^2 + b p + c (pogo/crazyflie/thrust_curve.hpp, the one copy), p in 0..65535,
// clamped at 0 below the zero crossing (p ~ 2460: the propeller spins but lifts nothing).
// Grams are gram-force (the curve was measured on a scale), so 1 g = 9.80665e-3 N whatever gravity
// the plant uses.

#include <cstdint>

#include "pogo/crazyflie/thrust_curve.hpp"

namespace pogo::emulator {

inline constexpr double kMaxMotorPwm = crazyflie::kPwmMax;

/// The force of one motor at this PWM [N]; PWM outside 0..65535 is clamped first.
double motor_thrust_n(double pwm);

/// The inverse on the curve's rising branch: the smallest PWM giving thrust_n, 0 for thrust_n <= 0,
/// 65535 above the curve's top. Non-finite input gives 0 (no thrust is the safe answer).
double motor_pwm_for(double thrust_n);

}  // namespace pogo::emulator
