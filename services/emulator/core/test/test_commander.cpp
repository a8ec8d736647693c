// The commander: thrust lock, watchdog, stop and notify-stop, range checks.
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
  EXPECT_EQ(c.watchdog(0), WatchdogState::kNoSetpoint);
  EXPECT_EQ(c.command(5 * kS), AttitudeCommand{});
}

TEST(Commander, ThrustIsLockedUntilOneSetpointWithThrustZero) {
  Commander c;
  ASSERT_TRUE(c.rpyt(sp(5.0f, 30000.0f), 0));
  EXPECT_TRUE(c.thrust_locked());
  EXPECT_EQ(c.command(1 * kMs).thrust_pwm, 0);
  EXPECT_NEAR(c.command(1 * kMs).roll_rad, 5.0 * M_PI / 180.0, 1e-9) << "attitude still tracked";
  ASSERT_TRUE(c.rpyt(sp(0.0f, 0.0f), 10 * kMs));
  EXPECT_FALSE(c.thrust_locked());
  ASSERT_TRUE(c.rpyt(sp(0.0f, 30000.0f), 20 * kMs));
  EXPECT_EQ(c.command(21 * kMs).thrust_pwm, 30000);
  ASSERT_TRUE(c.rpyt(sp(0.0f, 65535.0f), 30 * kMs));
  EXPECT_EQ(c.command(31 * kMs).thrust_pwm, 60000) << "the firmware caps legacy thrust";
  ASSERT_TRUE(c.rpyt(sp(0.0f, 999.0f), 40 * kMs));
  EXPECT_EQ(c.command(41 * kMs).thrust_pwm, 0) << "below 1000 is no thrust";
}

TEST(Commander, WatchdogLevelsAfter500msAndStopsAfter2s) {
  Commander c;
  ASSERT_TRUE(c.rpyt(sp(0.0f, 0.0f), 0));
  ASSERT_TRUE(c.rpyt({10.0f, -4.0f, 30.0f, 40000.0f}, 0));
  const AttitudeCommand fresh = c.command(500 * kMs);
  EXPECT_EQ(c.watchdog(500 * kMs), WatchdogState::kFresh);
  EXPECT_NEAR(fresh.roll_rad, 10.0 * M_PI / 180.0, 1e-9);
  EXPECT_NEAR(fresh.pitch_rad, -4.0 * M_PI / 180.0, 1e-9);
  EXPECT_NEAR(fresh.yaw_rate_radps, -30.0 * M_PI / 180.0, 1e-9) << "the firmware negates the legacy yaw rate";
  EXPECT_EQ(fresh.thrust_pwm, 40000);

  const AttitudeCommand level = c.command(500 * kMs + 1);
  EXPECT_EQ(c.watchdog(500 * kMs + 1), WatchdogState::kLevelling);
  EXPECT_EQ(level.roll_rad, 0.0);
  EXPECT_EQ(level.pitch_rad, 0.0);
  EXPECT_EQ(level.yaw_rate_radps, 0.0);
  EXPECT_EQ(level.thrust_pwm, 40000) << "thrust is kept while levelling";

  EXPECT_EQ(c.command(2 * kS).thrust_pwm, 40000);
  EXPECT_EQ(c.command(2 * kS + 1), AttitudeCommand{});
  EXPECT_EQ(c.watchdog(2 * kS + 1), WatchdogState::kStopped);
}

TEST(Commander, SetpointsAfterALevelOutAreLockedAgain) {
  Commander c;
  ASSERT_TRUE(c.rpyt(sp(0.0f, 0.0f), 0));
  ASSERT_TRUE(c.rpyt(sp(0.0f, 40000.0f), 0));
  EXPECT_EQ(c.command(600 * kMs).thrust_pwm, 40000);  // levelling: the priority drops to disabled
  ASSERT_TRUE(c.rpyt(sp(0.0f, 40000.0f), 700 * kMs));
  EXPECT_TRUE(c.thrust_locked());
  EXPECT_EQ(c.command(701 * kMs).thrust_pwm, 0);
  ASSERT_TRUE(c.rpyt(sp(0.0f, 0.0f), 710 * kMs));
  ASSERT_TRUE(c.rpyt(sp(0.0f, 40000.0f), 720 * kMs));
  EXPECT_EQ(c.command(721 * kMs).thrust_pwm, 40000);
}

TEST(Commander, StopSetpointStopsTheMotorsAndFeedsTheWatchdog) {
  Commander c;
  ASSERT_TRUE(c.rpyt(sp(0.0f, 0.0f), 0));
  ASSERT_TRUE(c.rpyt(sp(3.0f, 40000.0f), 0));
  c.stop(100 * kMs);
  EXPECT_EQ(c.command(101 * kMs), AttitudeCommand{});
  EXPECT_EQ(c.watchdog(101 * kMs), WatchdogState::kFresh);
  ASSERT_TRUE(c.rpyt(sp(0.0f, 40000.0f), 200 * kMs));
  EXPECT_EQ(c.command(201 * kMs).thrust_pwm, 40000) << "a stop does not lock the thrust";
}

TEST(Commander, NotifyStopLetsTheLastSetpointAge) {
  Commander c;
  ASSERT_TRUE(c.rpyt(sp(0.0f, 0.0f), 0));
  ASSERT_TRUE(c.rpyt(sp(2.0f, 40000.0f), 0));
  c.notify_stop();
  EXPECT_EQ(c.command(100 * kMs).thrust_pwm, 40000);
  EXPECT_EQ(c.command(2 * kS + 1).thrust_pwm, 0);
  Commander d;
  ASSERT_TRUE(d.rpyt(sp(0.0f, 0.0f), 0));
  d.notify_stop();
  ASSERT_TRUE(d.rpyt(sp(0.0f, 40000.0f), 10 * kMs));
  EXPECT_EQ(d.command(11 * kMs).thrust_pwm, 40000) << "the lowest priority is not 'disabled': no relock";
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
  EXPECT_EQ(c.command(400 * kMs).thrust_pwm, 30000) << "rejected setpoints change nothing";
  EXPECT_EQ(c.watchdog(501 * kMs), WatchdogState::kLevelling) << "and do not feed the watchdog";
}

}  // namespace
}  // namespace pogo::emulator
