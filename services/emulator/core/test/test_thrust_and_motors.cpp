// The PWM -> thrust curve and the power distribution into four motors.
#include <gtest/gtest.h>

#include "emulator_test_support.hpp"
#include "pogo/emulator/power_distribution.hpp"
#include "pogo/model/rotor_allocation.hpp"

namespace pogo::emulator {
namespace {

using test::airframe;

TEST(ThrustCurve, MatchesTheMeasuredPolynomial) {
  const double grams = 1.71479058e-9 * 40000.0 * 40000.0 + 8.80284482e-5 * 40000.0 - 0.221152097;
  EXPECT_NEAR(motor_thrust_n(40000.0), grams * 9.80665e-3, 1e-15);
  EXPECT_EQ(motor_thrust_n(0.0), 0.0) << "clamped at zero below the crossing";
  EXPECT_EQ(motor_thrust_n(2000.0), 0.0);
  EXPECT_NEAR(motor_thrust_n(65535.0), 12.912e-3 * 9.80665, 1e-4);
  EXPECT_EQ(motor_thrust_n(1e9), motor_thrust_n(65535.0));
  EXPECT_EQ(motor_thrust_n(NAN), 0.0);
}

TEST(ThrustCurve, InverseIsExactOnTheRisingBranch) {
  for (double pwm = 3000.0; pwm <= 65535.0; pwm += 1234.5) EXPECT_NEAR(motor_pwm_for(motor_thrust_n(pwm)), pwm, 1e-6);
  EXPECT_EQ(motor_pwm_for(0.0), 0.0);
  EXPECT_EQ(motor_pwm_for(-1.0), 0.0);
  EXPECT_EQ(motor_pwm_for(NAN), 0.0);
  EXPECT_EQ(motor_pwm_for(1.0), kMaxMotorPwm);
  // The 33 g vehicle hovers near PWM 49,000: a quarter of its weight is 8.25 g per motor.
  EXPECT_NEAR(test::hover_pwm(airframe()), 49160.0, 50.0);
}

TEST(PowerDistribution, ZeroThrustStopsEveryMotor) {
  const PowerDistribution power(airframe());
  const MotorOutput out = power.distribute(0, Eigen::Vector3d(1e-3, -1e-3, 1e-4));
  EXPECT_EQ(out.force_n, Eigen::Vector4d::Zero());
  for (auto pwm : out.pwm) EXPECT_EQ(pwm, 0);
}

TEST(PowerDistribution, SpreadsTorquesAboutTheBasePwm) {
  const model::QuadParams p = airframe();
  const PowerDistribution power(p);
  const MotorOutput level = power.distribute(40000, Eigen::Vector3d::Zero());
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(level.pwm[static_cast<std::size_t>(i)], 40000);
    EXPECT_NEAR(level.force_n[i], motor_thrust_n(40000.0), 1e-12);
  }
  const Eigen::Vector3d torque(2e-4, -1e-4, 5e-5);
  const MotorOutput out = power.distribute(40000, torque);
  const Eigen::Vector4d wrench = model::quad_allocation(p).wrench(out.force_n);
  EXPECT_NEAR(wrench[0], 4.0 * motor_thrust_n(40000.0), 1e-5);
  // Whole PWM steps cost about 1e-5 N per motor, so the torques come out to within ~1e-6 N m.
  EXPECT_TRUE(wrench.tail<3>().isApprox(torque, 2e-2)) << wrench.tail<3>().transpose();
  EXPECT_GT(out.force_n[2] + out.force_n[3], out.force_n[0] + out.force_n[1]) << "roll: left motors M3, M4 push";
}

TEST(PowerDistribution, KeepsEveryMotorWithinItsLimits) {
  const model::QuadParams p = airframe();
  const PowerDistribution power(p);
  EXPECT_DOUBLE_EQ(power.force_limit_n(), p.rotor_force_max_n);
  for (const double roll : {-1e-2, -1e-3, 0.0, 1e-3, 1e-2}) {
    for (const std::uint16_t base : std::array<std::uint16_t, 4>{1000, 20000, 60000, 65535}) {
      const MotorOutput out = power.distribute(base, Eigen::Vector3d(roll, 0.5 * roll, 0.1 * roll));
      EXPECT_TRUE((out.force_n.array() >= 0.0).all() && (out.force_n.array() <= p.rotor_force_max_n).all())
          << out.force_n.transpose();
      if (roll != 0.0 && base >= 20000) {
        const double realised = model::quad_allocation(p).wrench(out.force_n)[1];
        EXPECT_GT(realised * roll, 0.0) << "saturated, the roll torque keeps its sign";
      }
    }
  }
  EXPECT_THROW(power.distribute(30000, Eigen::Vector3d(NAN, 0.0, 0.0)), std::invalid_argument);
}

}  // namespace
}  // namespace pogo::emulator
