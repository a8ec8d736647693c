// The supervisor's state machine alone (supervisor.hpp), tick by tick: the transitions a client meets.
#include <gtest/gtest.h>

#include "emulator_test_support.hpp"
#include "pogo/emulator/supervisor.hpp"

namespace pogo::emulator {
namespace {

using S = SupervisorState;
using test::kMs;
using test::kS;

struct Machine {
  Supervisor sup{true, 0};
  StampNs now = 0;
  SupervisorInputs in;
  bool feeding = false;  ///< a fresh setpoint every tick
  void run(StampNs for_ns) {
    for (const StampNs end = now + for_ns; now < end; now += kMs) {
      if (feeding) in.setpoint_ns = now;
      sup.update(now, in);
    }
  }
  void flying() {  // the motors above idle, a fresh setpoint
    in.motors_above_idle = true;
    in.setpoint_ns = now;
    run(10 * kMs);
  }
};

TEST(Supervisor, BootsReadyToFlyWhenItArmsItselfAndWaitsForArmingOtherwise) {
  EXPECT_EQ(Supervisor(true, 0).state(), S::kReadyToFly);
  Supervisor manual(false, 0);
  EXPECT_EQ(manual.state(), S::kPreFlChecksPassed);
  EXPECT_FALSE(manual.motors_allowed());
  EXPECT_TRUE(manual.bitfield() & crtp::supervisor_bit(crtp::SupervisorQuery::kCanBeArmed));
  EXPECT_TRUE(manual.request_arming(true));
  manual.update(kMs, SupervisorInputs{});
  EXPECT_EQ(manual.state(), S::kReadyToFly);
  EXPECT_TRUE(manual.request_arming(true)) << "already armed: a no-op that succeeds";
}

TEST(Supervisor, InFlightAStaleSetpointLevelsThenLocksAndAFreshOneBringsItBack) {
  Machine m;
  m.flying();
  EXPECT_EQ(m.sup.state(), S::kFlying);
  m.run(600 * kMs);
  EXPECT_EQ(m.sup.state(), S::kWarningLevelOut);
  EXPECT_TRUE(m.sup.levelling());
  EXPECT_TRUE(m.sup.bitfield() & crtp::supervisor_bit(crtp::SupervisorQuery::kCanFly)) << "the motors still run";
  m.flying();
  EXPECT_EQ(m.sup.state(), S::kFlying) << "a fresh setpoint within 2 s: flying again";
  m.run(2100 * kMs);
  EXPECT_EQ(m.sup.state(), S::kLocked);
  m.flying();
  EXPECT_EQ(m.sup.state(), S::kLocked) << "only a power cycle leaves it";
  EXPECT_FALSE(m.sup.request_arming(true));
}

TEST(Supervisor, LandedThenReadyAgainAfterTheLandedTimeout) {
  Machine m;
  m.flying();
  m.in.motors_above_idle = false;  // stop setpoints keep the watchdog fed, the motors off
  for (int k = 0; k < 60; ++k) {
    m.in.setpoint_ns = m.now;
    m.run(100 * kMs);
  }
  EXPECT_EQ(m.sup.state(), S::kReadyToFly) << "2 s to landed, 3 s landed, then the checks again";
  EXPECT_FALSE(m.sup.locked());
}

TEST(Supervisor, AnEmergencyStopLocksFromFlightAndFromACrash) {
  Machine m;
  m.flying();
  m.sup.emergency_stop();
  m.run(3 * kMs);
  EXPECT_EQ(m.sup.state(), S::kLocked);
  Machine crashed;
  crashed.flying();
  crashed.feeding = true;  // its setpoints fresh: a crash, not the watchdog
  crashed.in.up_cosine = 0.2;  // tipped past 60 degrees
  crashed.run(1100 * kMs);
  EXPECT_EQ(crashed.sup.state(), S::kCrashed);
  EXPECT_TRUE(crashed.sup.crashed());
  EXPECT_FALSE(crashed.sup.request_crash_recovery()) << "still tumbled";
  crashed.sup.emergency_stop();
  crashed.run(2 * kMs);
  EXPECT_EQ(crashed.sup.state(), S::kLocked);
}

TEST(Supervisor, DisarmingInFlightLocksAndOnTheGroundAStockVehicleArmsItselfAgain) {
  Machine m;
  m.flying();
  EXPECT_TRUE(m.sup.request_arming(false));
  m.run(3 * kMs);
  EXPECT_EQ(m.sup.state(), S::kLocked);
  Supervisor ground(true, 0);
  EXPECT_TRUE(ground.request_arming(false));
  for (StampNs t = 0; t < 5 * kMs; t += kMs) ground.update(t, SupervisorInputs{});
  EXPECT_EQ(ground.state(), S::kReadyToFly);
  EXPECT_TRUE(ground.armed());
}

TEST(Supervisor, TheEmergencyStopWatchdogAndTheStopParam) {
  Machine m;
  m.sup.kick_emergency_watchdog(0);
  m.flying();
  m.run(990 * kMs);
  EXPECT_FALSE(m.sup.locked());
  m.run(20 * kMs);
  EXPECT_TRUE(m.sup.locked()) << "no kick for 1 s";
  Machine p;
  p.in.stop_param = true;
  p.run(3 * kMs);
  EXPECT_TRUE(p.sup.locked());
}

}  // namespace
}  // namespace pogo::emulator
