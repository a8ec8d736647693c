// The commander: thrust lock, stop and notify-stop, range checks. Its watchdog is the supervisor's (test_supervisor.cpp).
#include <gtest/gtest.h>

#include "emulator_test_support.hpp"
#include "pogo/emulator/commander.hpp"

namespace pogo::emulator {
namespace {

using test::kMs;
using test::kS;

crtp::RpytSetpoint sp(float roll_deg, float thrust) { return {roll_deg, 0.0f, 0.0f, thrust}; }

TEST(Commander, NothingBeforeTheFirstSetpoint) {
  Commander c;
  EXPECT_FALSE(c.stamp_ns().has_value());
  EXPECT_EQ(c.setpoint(), AttitudeCommand{});
}

TEST(Commander, ThrustIsLockedUntilOneSetpointWithThrustZero) {
  Commander c;
  ASSERT_TRUE(c.rpyt(sp(5.0f, 30000.0f), 0));
  EXPECT_TRUE(c.thrust_locked());
  EXPECT_EQ(c.setpoint().thrust_pwm, 0);
  EXPECT_NEAR(c.setpoint().roll_rad, 5.0 * M_PI / 180.0, 1e-9) << "attitude still tracked";
  ASSERT_TRUE(c.rpyt(sp(0.0f, 0.0f), 10 * kMs));
  EXPECT_FALSE(c.thrust_locked());
  ASSERT_TRUE(c.rpyt(sp(0.0f, 30000.0f), 20 * kMs));
  EXPECT_EQ(c.setpoint().thrust_pwm, 30000);
  ASSERT_TRUE(c.rpyt(sp(0.0f, 65535.0f), 30 * kMs));
  EXPECT_EQ(c.setpoint().thrust_pwm, 60000) << "the firmware caps legacy thrust";
  ASSERT_TRUE(c.rpyt(sp(0.0f, 999.0f), 40 * kMs));
  EXPECT_EQ(c.setpoint().thrust_pwm, 0) << "below 1000 is no thrust";
}

TEST(Commander, TheSetpointIsKeptAsItArrivedWithItsStamp) {
  Commander c;
  ASSERT_TRUE(c.rpyt(sp(0.0f, 0.0f), 0));
  ASSERT_TRUE(c.rpyt({10.0f, -4.0f, 30.0f, 40000.0f}, 7 * kMs));
  EXPECT_EQ(c.stamp_ns(), std::optional<StampNs>(7 * kMs));
  EXPECT_NEAR(c.setpoint().roll_rad, 10.0 * M_PI / 180.0, 1e-9);
  EXPECT_NEAR(c.setpoint().pitch_rad, -4.0 * M_PI / 180.0, 1e-9);
  EXPECT_NEAR(c.setpoint().yaw_rate_radps, -30.0 * M_PI / 180.0, 1e-9) << "the firmware negates the legacy yaw rate";
  EXPECT_EQ(c.setpoint().thrust_pwm, 40000);
}

TEST(Commander, TheThrustLockOpensOnceUntilThePowerCycle) {
  // The current firmware drops the commander's priority to "disabled" only at boot: a gap in the setpoints does not
  // lock the thrust again (the supervisor levels and locks the vehicle instead).
  Commander c;
  ASSERT_TRUE(c.rpyt(sp(0.0f, 0.0f), 0));
  ASSERT_TRUE(c.rpyt(sp(0.0f, 40000.0f), 0));
  ASSERT_TRUE(c.rpyt(sp(0.0f, 40000.0f), 5 * kS));
  EXPECT_FALSE(c.thrust_locked());
  EXPECT_EQ(c.setpoint().thrust_pwm, 40000);
}

TEST(Commander, StopSetpointStopsTheMotorsAndIsFresh) {
  Commander c;
  ASSERT_TRUE(c.rpyt(sp(0.0f, 0.0f), 0));
  ASSERT_TRUE(c.rpyt(sp(3.0f, 40000.0f), 0));
  c.stop(100 * kMs);
  EXPECT_EQ(c.setpoint(), AttitudeCommand{});
  EXPECT_EQ(c.stamp_ns(), std::optional<StampNs>(100 * kMs));
  ASSERT_TRUE(c.rpyt(sp(0.0f, 40000.0f), 200 * kMs));
  EXPECT_EQ(c.setpoint().thrust_pwm, 40000) << "a stop does not lock the thrust";
}

TEST(Commander, NotifyStopDoesNotRelock) {
  Commander d;
  ASSERT_TRUE(d.rpyt(sp(0.0f, 0.0f), 0));
  d.notify_stop();
  ASSERT_TRUE(d.rpyt(sp(0.0f, 40000.0f), 10 * kMs));
  EXPECT_EQ(d.setpoint().thrust_pwm, 40000) << "the lowest priority is not 'disabled': no relock";
}

TEST(Commander, OutOfRangeSetpointsAreRejectedWhole) {
  Commander c;
  ASSERT_TRUE(c.rpyt(sp(0.0f, 0.0f), 0));
  ASSERT_TRUE(c.rpyt(sp(1.0f, 30000.0f), 0));
  EXPECT_FALSE(c.rpyt(sp(95.0f, 50000.0f), 100 * kMs));
  EXPECT_FALSE(c.rpyt({0.0f, -90.0f, 0.0f, 50000.0f}, 100 * kMs));
  EXPECT_FALSE(c.rpyt({0.0f, 0.0f, 2500.0f, 50000.0f}, 100 * kMs));
  EXPECT_FALSE(c.rpyt({NAN, 0.0f, 0.0f, 50000.0f}, 100 * kMs));
  EXPECT_FALSE(c.rpyt({0.0f, 0.0f, INFINITY, 50000.0f}, 100 * kMs));
  EXPECT_FALSE(c.rpyt({0.0f, 0.0f, 0.0f, NAN}, 100 * kMs));
  EXPECT_EQ(c.setpoint().thrust_pwm, 30000) << "rejected setpoints change nothing";
  EXPECT_EQ(c.stamp_ns(), std::optional<StampNs>(0)) << "and do not feed the watchdog";
}

}  // namespace
}  // namespace pogo::emulator
