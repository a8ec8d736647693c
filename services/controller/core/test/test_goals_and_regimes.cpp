// Every goal's decision carries its reason; a restored goal resumes only a vehicle still in the air; each
// regime change is counted once, with the reason the service logs.
#include <gtest/gtest.h>

#include "controller_test_support.hpp"

namespace pogo::controller {
namespace {

using test::arrives;

using graph::CommandKind;
using graph::GoalMode;
using test::goal_at;
using test::kMs;
using test::kS;
using test::kT0;
using test::kVehicle;
using test::state_at;

const Eigen::Vector3d kAt(0.0, 0.0, 0.3);

TEST(GoalDecision, ARefusalNamesTheLimitAndTheValue) {
  FlightController fc(test::shipped(), kVehicle);
  const auto high = arrives(fc, goal_at({0.0, 0.0, 100.0}, GoalMode::kHover, kT0));
  EXPECT_FALSE(high);
  EXPECT_EQ(high.reason, "goal z 100 m is above limits.goal_max_m 2.5 m");
  EXPECT_EQ(arrives(fc, goal_at({0.0, 0.0, -1.0}, GoalMode::kHover, kT0)).reason, "goal z -1 m is below limits.goal_min_m 0.05 m");
  EXPECT_EQ(arrives(fc, goal_at({5.0, 0.0, 0.3}, GoalMode::kBounce, kT0)).reason, "goal x 5 m is above limits.goal_max_m 3 m");
  EXPECT_EQ(arrives(fc, goal_at({0.0, 0.0, std::nan("")}, GoalMode::kHover, kT0)).reason,
            "the goal position and yaw must be finite");
  EXPECT_EQ(arrives(fc, goal_at(kAt, static_cast<GoalMode>(9), kT0)).reason, "unknown goal mode 9");
  auto other = goal_at(kAt, GoalMode::kHover, kT0);
  other.vehicle_id = kVehicle + 1;
  EXPECT_FALSE(arrives(fc, other));
  EXPECT_EQ(fc.stats().rejected_goals, 5u);
  EXPECT_FALSE(fc.goal());  // nothing refused became the goal in force

  const auto ok = arrives(fc, goal_at(kAt, GoalMode::kHover, kT0));
  EXPECT_TRUE(ok);
  EXPECT_EQ(ok.reason, "vehicle 7 has no stand (stands:): its landing will end on its side");
  ASSERT_TRUE(fc.goal());
  EXPECT_EQ(fc.goal()->stamp_ns, kT0);
}

TEST(GoalDecision, AGoalHeldByTheEmergencyStopSaysSo) {
  FlightController fc(test::shipped(), kVehicle);
  ASSERT_TRUE(arrives(fc, goal_at(kAt, GoalMode::kEmergencyStop, kT0)));
  const auto held = arrives(fc, goal_at(kAt, GoalMode::kHover, kT0 + kS));
  EXPECT_FALSE(held);
  EXPECT_EQ(held.reason, "held by the emergency stop: a goal must come at least safety.estop_hold_s 2 s after it");
  EXPECT_EQ(fc.goal()->mode, GoalMode::kEmergencyStop);
  // A repeated e-stop restarts the hold.
  ASSERT_TRUE(arrives(fc, goal_at(kAt, GoalMode::kEmergencyStop, kT0 + 2 * kS)));
  EXPECT_FALSE(arrives(fc, goal_at(kAt, GoalMode::kHover, kT0 + 3 * kS)));
  EXPECT_TRUE(arrives(fc, goal_at(kAt, GoalMode::kHover, kT0 + 4 * kS)));
}

graph::Goal restored(const Eigen::Vector3d& at, GoalMode mode, std::int64_t stamp_ns) {
  graph::Goal g = goal_at(at, mode, stamp_ns);
  g.origin = graph::GoalOrigin::kRestored;
  return g;
}

TEST(RestoredGoal, AVehicleOnTheGroundWaitsForANewGoal) {
  FlightController fc(test::shipped(), kVehicle);
  ASSERT_TRUE(arrives(fc, restored(kAt, GoalMode::kHover, kT0)));
  const std::int64_t t = kT0 + 5 * kS;
  const auto c = fc.on_state(state_at({0.0, 0.0, 0.018}, t), t);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->kind, CommandKind::kStop);
  EXPECT_EQ(fc.regime(), Regime::kStopped);
  EXPECT_NE(fc.regime_reason().find("restored goal not resumed: the vehicle is on the ground"), std::string::npos)
      << fc.regime_reason();
  EXPECT_EQ(fc.on_state(state_at({0.0, 0.0, 0.018}, t + 10 * kMs), t + 10 * kMs)->kind, CommandKind::kStop);
  // A goal asked for after the restart flies it.
  ASSERT_TRUE(arrives(fc, goal_at(kAt, GoalMode::kHover, t + 15 * kMs)));
  EXPECT_EQ(fc.on_state(state_at({0.0, 0.0, 0.018}, t + 20 * kMs), t + 20 * kMs)->kind, CommandKind::kFly);
}

TEST(RestoredGoal, AVehicleStillInTheAirFliesOnAndIsCoveredByTheSafeLevel) {
  const Params p = test::shipped();
  FlightController fc(p, kVehicle);
  ASSERT_TRUE(arrives(fc, restored(kAt, GoalMode::kHover, kT0)));
  const std::int64_t t = kT0 + 5 * kS;
  EXPECT_EQ(fc.on_state(state_at({0.0, 0.0, 0.25}, t), t)->kind, CommandKind::kFly);
  EXPECT_EQ(fc.regime(), Regime::kFlying);
  auto bad = state_at(kAt, t + 10 * kMs);
  bad.validity = graph::StateValidity::kInvalid;
  EXPECT_EQ(fc.on_state(bad, t + 10 * kMs)->kind, CommandKind::kSafeLevel);
}

TEST(RestoredGoal, NothingIsCommandedBeforeTheFirstStateShowsWhetherTheVehicleFlies) {
  // A restarted controller's watchdog runs before DDS has delivered its first state: a stop then would cut the motors
  // of a vehicle in the air (the fault suite saw it 1.1 s after a kill mid-bounce), a flight command would lift one
  // on the ground. So nothing, and the radio bridge's stale descent keeps the vehicle until a state comes.
  FlightController fc(test::shipped(), kVehicle);
  ASSERT_TRUE(arrives(fc, restored(kAt, GoalMode::kBounce, kT0)));
  const std::int64_t t = kT0 + 5 * kS;
  EXPECT_FALSE(fc.tick(t)) << "no state yet";
  EXPECT_FALSE(fc.tick(t + 500 * kMs));
  auto stale = state_at({0.0, 0.0, 0.41}, t);
  stale.validity = graph::StateValidity::kInvalid;
  EXPECT_FALSE(fc.on_state(stale, t + 510 * kMs)) << "nor on an unusable one";
  EXPECT_EQ(fc.on_state(state_at({0.0, 0.0, 0.41}, t + 520 * kMs), t + 520 * kMs)->kind, CommandKind::kFly);
  EXPECT_EQ(fc.stats().watchdog_commands, 0u);
}

TEST(Regime, EachTransitionIsCountedOnceWithItsReason) {
  const Params p = test::shipped();
  FlightController fc(p, kVehicle);
  EXPECT_EQ(fc.regime(), Regime::kIdle);
  ASSERT_TRUE(arrives(fc, goal_at(kAt, GoalMode::kHover, kT0)));
  std::int64_t t = kT0 + 10 * kMs;
  for (int i = 0; i < 5; ++i, t += 10 * kMs) ASSERT_EQ(fc.on_state(state_at(kAt, t), t)->kind, CommandKind::kFly);
  EXPECT_EQ(fc.regime(), Regime::kFlying);
  EXPECT_EQ(fc.regime_reason(), "hover goal at (0.00, 0.00, 0.30)");
  EXPECT_EQ(fc.stats().transitions, 1u);
  // The states stop: the watchdog's safe level, then the stop at the predicted touchdown (0.743 s from 0.3 m).
  const std::int64_t lost = t + 100 * kMs;
  ASSERT_EQ(fc.tick(lost)->kind, CommandKind::kSafeLevel);
  EXPECT_EQ(fc.regime(), Regime::kSafeLevel);
  const std::string why = "no state within safety.max_state_age_s; touchdown predicted in 0.743 s (from z 0.300 m, v_z 0.00 m/s)";
  EXPECT_EQ(fc.regime_reason(), why);
  for (std::int64_t u = lost; u < lost + 750 * kMs; u += 10 * kMs) ASSERT_EQ(fc.tick(u)->kind, CommandKind::kSafeLevel);
  EXPECT_EQ(fc.stats().transitions, 2u);
  ASSERT_EQ(fc.tick(lost + 760 * kMs)->kind, CommandKind::kStop);
  EXPECT_EQ(fc.regime(), Regime::kStopped);
  EXPECT_EQ(fc.regime_reason(), "safe level: motors off at the predicted touchdown (" + why + ")");
  (void)fc.tick(lost + 2 * kS);
  EXPECT_EQ(fc.stats().transitions, 3u);
  ASSERT_TRUE(arrives(fc, goal_at(kAt, GoalMode::kEmergencyStop, lost + 2 * kS)));
  EXPECT_EQ(fc.regime(), Regime::kEmergencyStop);
  EXPECT_EQ(fc.stats().transitions, 4u);
}

TEST(Regime, ASafeLevelLongerThanSafeLevelSIsCutThere) {
  Params p = test::shipped();
  p.safety.safe_level_s = 0.5;  // shorter than the 0.743 s the sink from 0.3 m takes
  FlightController fc(p, kVehicle);
  ASSERT_TRUE(arrives(fc, goal_at(kAt, GoalMode::kHover, kT0)));
  ASSERT_EQ(fc.on_state(state_at(kAt, kT0 + 10 * kMs), kT0 + 10 * kMs)->kind, CommandKind::kFly);
  const std::int64_t lost = kT0 + 100 * kMs;
  ASSERT_EQ(fc.tick(lost)->kind, CommandKind::kSafeLevel);
  ASSERT_EQ(fc.tick(lost + 499 * kMs)->kind, CommandKind::kSafeLevel);
  ASSERT_EQ(fc.tick(lost + 500 * kMs)->kind, CommandKind::kStop);
  EXPECT_EQ(fc.regime_reason().rfind("safe level ran out after safety.safe_level_s 0.5 s (no state within", 0), 0u)
      << fc.regime_reason();
}

TEST(Regime, AStateBackInsideTheSafeLevelAtTheGroundStopsTheVehicle) {
  FlightController fc(test::shipped(), kVehicle);
  ASSERT_TRUE(arrives(fc, goal_at(kAt, GoalMode::kHover, kT0)));
  ASSERT_EQ(fc.on_state(state_at(kAt, kT0 + 10 * kMs), kT0 + 10 * kMs)->kind, CommandKind::kFly);
  ASSERT_EQ(fc.tick(kT0 + 100 * kMs)->kind, CommandKind::kSafeLevel);
  // The estimator is back while the spring holds the vehicle at the ground: not a take-off from there.
  const std::int64_t back = kT0 + 300 * kMs;
  EXPECT_EQ(fc.on_state(state_at({0.0, 0.0, 0.02}, back), back)->kind, CommandKind::kStop);
  EXPECT_EQ(fc.regime(), Regime::kStopped);
  EXPECT_EQ(fc.regime_reason(), "safe level: the state is back and shows the vehicle down (z 0.020 m)");
  EXPECT_EQ(fc.on_state(state_at(kAt, back + 10 * kMs), back + 10 * kMs)->kind, CommandKind::kStop) << "latched";
}

}  // namespace
}  // namespace pogo::controller

namespace pogo::controller {
namespace {

TEST(Land, AVehicleThatIsNotFlyingIsStoppedAtOnce) {
  FlightController fc(test::shipped(), test::kVehicle);
  // On the emulator's stand, 0.1 m up, never flown: a landing has nothing to do but stop the motors.
  ASSERT_TRUE(arrives(fc, test::goal_at({0.0, 0.0, 0.3}, graph::GoalMode::kLand, test::kT0)));
  const auto c = fc.on_state(test::state_at({0.0, 0.0, 0.1}, test::kT0 + test::kMs), test::kT0 + test::kMs);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->kind, graph::CommandKind::kStop);
  EXPECT_EQ(fc.regime(), Regime::kStopped);
  EXPECT_EQ(fc.regime_reason(), "land: the vehicle is not flying");
}

}  // namespace
}  // namespace pogo::controller
