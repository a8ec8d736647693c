#include <gtest/gtest.h>

#include <cmath>

#include "pogo/crtp/commander.hpp"
#include "pogo/radio_bridge/legacy_thrust.hpp"

namespace pogo::radio_bridge {
namespace {

const ThrustCurve kCurve{ThrustCurveParams{}};
const ThrustFloor kFloor{};

TEST(ThrustCurve, GoldenValuesOfTheMeasuredCurve) {
  EXPECT_NEAR(kCurve.grams(10000), 0.830611443, 1e-12);
  EXPECT_NEAR(kCurve.grams(30000), 3.963012871, 1e-12);
  EXPECT_NEAR(kCurve.grams(60000), 11.233800883, 1e-12);
  EXPECT_NEAR(kCurve.pwm(0.830611443), 10000.0, 1e-6);
  EXPECT_NEAR(kCurve.pwm(0.0), 2400.0689, 1e-4) << "where the measured force crosses zero";
}

TEST(ThrustCurve, InversionRoundTripsOverTheRisingRange) {
  for (double p = 2500; p <= ThrustCurve::kPwmMax; p += 250) {
    EXPECT_NEAR(kCurve.pwm(kCurve.grams(p)), p, 1e-6) << p;
  }
  EXPECT_EQ(kCurve.pwm(-0.3), 0.0) << "below the curve at PWM 0";
}

TEST(ThrustCurve, RejectsCurvesThatDoNotRise) {
  EXPECT_THROW(ThrustCurve(ThrustCurveParams{1e-9, -1e-4, 0.0}), std::invalid_argument);
  EXPECT_THROW(ThrustCurve(ThrustCurveParams{-1e-8, 1e-4, 0.0}), std::invalid_argument);
  EXPECT_THROW(ThrustCurve(ThrustCurveParams{NAN, 1e-4, 0.0}), std::invalid_argument);
  const ThrustCurve linear(ThrustCurveParams{0.0, 1e-4, 0.0});
  EXPECT_NEAR(linear.pwm(2.0), 20000.0, 1e-9);
}

TEST(LegacyThrust, NewtonsToPwm) {
  const double hover_n = 0.033 * 9.81;
  EXPECT_EQ(legacy_thrust(kCurve, kFloor, hover_n).pwm, 49169.0f);
  EXPECT_EQ(legacy_thrust(kCurve, kFloor, 4 * kCurve.grams(30000) * kNewtonsPerGram).pwm, 30000.0f);
  const LegacyThrust above_floor = legacy_thrust(kCurve, kFloor, 0.0327);
  EXPECT_EQ(above_floor.pwm, 10025.0f);
  EXPECT_FALSE(above_floor.floored);
}

TEST(LegacyThrust, AtOrBelowTheDescendEpsilonIsTheFloorPwm) {
  for (double t : {0.0, 0.01, 0.0326}) {
    const LegacyThrust l = legacy_thrust(kCurve, kFloor, t);
    EXPECT_EQ(l.pwm, 10000.0f) << t;
    EXPECT_TRUE(l.floored);
    EXPECT_FALSE(l.clamped);
  }
  const LegacyThrust other = legacy_thrust(kCurve, ThrustFloor{0.05, 12000}, 0.04);
  EXPECT_EQ(other.pwm, 12000.0f) << "configurable";
}

TEST(LegacyThrust, AboveTheRpytRangeIsClampedAndFlagged) {
  const LegacyThrust top = legacy_thrust(kCurve, kFloor, 0.45);
  EXPECT_EQ(top.pwm, crtp::kRpytMaxThrust);
  EXPECT_TRUE(top.clamped);
  EXPECT_FALSE(legacy_thrust(kCurve, kFloor, 0.4406).clamped);
}

}  // namespace
}  // namespace pogo::radio_bridge
