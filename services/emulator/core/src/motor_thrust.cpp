#include "pogo/emulator/motor_thrust.hpp"

#include "pogo/crazyflie/thrust_curve.hpp"

namespace pogo::emulator {
namespace {

const crazyflie::ThrustCurve& curve() {
  static const crazyflie::ThrustCurve c;  // the measured coefficients
  return c;
}

}  // namespace

double motor_thrust_n(double pwm) { return curve().motor_thrust_n(pwm); }

double motor_pwm_for(double thrust_n) { return curve().motor_pwm_for(thrust_n); }

}  // namespace pogo::emulator
