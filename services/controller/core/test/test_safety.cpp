#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "controller_test_support.hpp"
#include "pogo/graph/stamps.hpp"

namespace pogo::controller {
namespace {

using test::arrives;

using graph::CommandKind;
using graph::GoalMode;
using test::goal_at;
using test::kMs;
using test::kT0;
using test::kVehicle;
using test::state_at;

const Eigen::Vector3d kAt(0.0, 0.0, 0.3);

// A controller that has flown once at kT0 + 10 ms, so it counts as airborne.
struct Flying : ::testing::Test {
  Params p = test::shipped();
  FlightController fc{p, kVehicle};
  void SetUp() override {
    fc.on_clock(test::estimator_clock());  // one clock: the states' ages are judged
    ASSERT_TRUE(arrives(fc, goal_at(kAt, GoalMode::kHover, kT0)));
    ASSERT_EQ(command(state_at(kAt, kT0 + 10 * kMs), kT0 + 10 * kMs).kind, CommandKind::kFly);
  }
  graph::ControlCommand command(const graph::VehicleState& s, std::int64_t now_ns) {
    const auto c = fc.on_state(s, now_ns);
    EXPECT_TRUE(c.has_value());
    return c.value_or(graph::ControlCommand{});
  }
  // From a hover at kAt (the weight held exactly), level at safe_thrust_n sinks at g - T/m: the foot touches after
  // sqrt(2 (z - rest_length) / (g - T/m)), 0.743 s, and the motors go off touchdown_delay_s later.
  std::int64_t safe_level_ns() const {
    const double sink_mps2 = p.gravity_mps2 - p.safety.safe_thrust_n / p.mass_kg;
    return graph::to_ns(std::sqrt(2.0 * (kAt.z() - p.bhc.rest_length_m) / sink_mps2) + p.safety.touchdown_delay_s);
  }
  // Feeds the state produced by make(stamp) every 10 ms from `from_ns`, with now = stamp: the safe level
  // until the predicted touchdown (to within one 10 ms step), then the stop, latched.
  template <class Make>
  void expect_safe_level_then_stop(std::int64_t from_ns, Make make) {
    const std::int64_t safe_ns = safe_level_ns();
    ASSERT_NEAR(static_cast<double>(safe_ns) * 1e-9, 0.753, 0.001);
    std::int64_t t = from_ns;
    for (; t < from_ns + safe_ns - 10 * kMs; t += 10 * kMs) {
      const graph::ControlCommand c = command(make(t), t);
      ASSERT_EQ(c.kind, CommandKind::kSafeLevel) << "at +" << (t - from_ns) / kMs << " ms";
      EXPECT_EQ(c.thrust_n, p.safety.safe_thrust_n);
      EXPECT_EQ(c.roll_rad, 0.0);
      EXPECT_EQ(c.pitch_rad, 0.0);
      EXPECT_EQ(c.yaw_rate_radps, 0.0);
    }
    t = from_ns + safe_ns + 10 * kMs;
    EXPECT_EQ(command(make(t), t).kind, CommandKind::kStop);
    EXPECT_EQ(fc.regime(), Regime::kStopped);
    EXPECT_EQ(fc.regime_reason().rfind("safe level: motors off at the predicted touchdown (", 0), 0u) << fc.regime_reason();
    // Latched: even a good state does not fly again without a new goal.
    const std::int64_t later = t + 10 * kMs;
    EXPECT_EQ(command(state_at(kAt, later), later).kind, CommandKind::kStop);
    ASSERT_TRUE(arrives(fc, goal_at(kAt, GoalMode::kHover, later + 5 * kMs)));
    EXPECT_EQ(command(state_at(kAt, later + 10 * kMs), later + 10 * kMs).kind, CommandKind::kFly);
  }
};

TEST_F(Flying, StaleStatesGiveSafeLevelThenStop) {
  // Samples that are 60 ms old when they arrive (the limit is 50 ms).
  expect_safe_level_then_stop(kT0 + 20 * kMs, [](std::int64_t now) { return state_at(kAt, now - 60 * kMs + 1); });
  EXPECT_GT(fc.stats().stale_states, 70u);
}

TEST_F(Flying, InvalidStatesGiveSafeLevelThenStop) {
  expect_safe_level_then_stop(kT0 + 20 * kMs, [](std::int64_t now) {
    graph::VehicleState s = state_at(kAt, now);
    s.validity = graph::StateValidity::kInvalid;
    return s;
  });
  EXPECT_EQ(fc.stats().invalid_states, 76u);
}

TEST_F(Flying, NonFiniteStatesGiveSafeLevelThenStopAndCount) {
  expect_safe_level_then_stop(kT0 + 20 * kMs, [](std::int64_t now) {
    graph::VehicleState s = state_at(kAt, now);
    s.velocity_mps.y() = std::numeric_limits<double>::quiet_NaN();
    return s;
  });
  EXPECT_EQ(fc.stats().nonfinite_states, 76u);
}

TEST_F(Flying, ANonUnitRotationIsInvalid) {
  graph::VehicleState s = state_at(kAt, kT0 + 20 * kMs);
  s.attitude.coeffs() *= 1.1;
  EXPECT_EQ(command(s, kT0 + 20 * kMs).kind, CommandKind::kSafeLevel);
  EXPECT_EQ(fc.stats().invalid_states, 1u);
}

TEST_F(Flying, AGoodStateInsideTheSafePeriodResumesFlight) {
  graph::VehicleState bad = state_at(kAt, kT0 + 20 * kMs);
  bad.validity = graph::StateValidity::kInvalid;
  EXPECT_EQ(command(bad, kT0 + 20 * kMs).kind, CommandKind::kSafeLevel);
  EXPECT_EQ(command(state_at(kAt, kT0 + 500 * kMs), kT0 + 500 * kMs).kind, CommandKind::kFly);
  // A new dropout starts a new safe level, with its own prediction from the state flown on at 500 ms (held until 510 ms).
  bad.time.stamp_ns = kT0 + 510 * kMs;
  EXPECT_EQ(command(bad, kT0 + 510 * kMs).kind, CommandKind::kSafeLevel);
  EXPECT_EQ(command(bad, kT0 + 510 * kMs + safe_level_ns() - kMs).kind, CommandKind::kSafeLevel);
  EXPECT_EQ(command(bad, kT0 + 510 * kMs + safe_level_ns() + kMs).kind, CommandKind::kStop);
}

TEST_F(Flying, TheTouchdownIsPredictedFromTheLastMeasuredStateNotFromTheEstimatorsPredictions) {
  // The mocap freezes after the state at 10 ms: the estimator's predictions drift down (3 mm, -0.04 m/s in 0.1 s)
  // while the vehicle hovers on; then the state goes invalid.
  for (std::int64_t t = kT0 + 20 * kMs; t <= kT0 + 110 * kMs; t += 10 * kMs) {
    graph::VehicleState s = state_at({0.0, 0.0, 0.3 - 0.03 * 1e-9 * static_cast<double>(t - kT0 - 10 * kMs)}, t);
    s.velocity_mps.z() = -0.04;
    s.validity = graph::StateValidity::kPredicting;
    ASSERT_EQ(command(s, t).kind, CommandKind::kFly);
  }
  graph::VehicleState bad = state_at(kAt, kT0 + 120 * kMs);
  bad.validity = graph::StateValidity::kInvalid;
  ASSERT_EQ(command(bad, kT0 + 120 * kMs).kind, CommandKind::kSafeLevel);
  // From the predictions (0.297 m, -0.04 m/s) the motors would go off at +0.711 s, 30 ms before the touchdown;
  // from the measured hover, at +0.753 s or a little later (the last thrust, raised against the drift, held).
  std::int64_t off = 0;
  for (std::int64_t t = kT0 + 130 * kMs; t < kT0 + 2 * test::kS && off == 0; t += kMs) {
    bad.time.stamp_ns = t;
    if (command(bad, t).kind == CommandKind::kStop) off = t - kT0 - 120 * kMs;
  }
  EXPECT_GE(off, safe_level_ns() - 2 * kMs);
  EXPECT_LE(off, safe_level_ns() + 30 * kMs);
}

TEST_F(Flying, TheWatchdogCoversStatesThatStopComing) {
  EXPECT_FALSE(fc.tick(kT0 + 60 * kMs).has_value()) << "answered 50 ms ago: nothing to add";
  const auto first = fc.tick(kT0 + 61 * kMs);
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->kind, CommandKind::kSafeLevel);
  EXPECT_EQ(first->time.stamp_ns, kT0 + 61 * kMs);
  EXPECT_EQ(first->time.mocap_frame, 0u) << "derived from no mocap frame";
  EXPECT_EQ(fc.tick(kT0 + 61 * kMs + safe_level_ns() - kMs)->kind, CommandKind::kSafeLevel);
  EXPECT_EQ(fc.tick(kT0 + 61 * kMs + safe_level_ns() + kMs)->kind, CommandKind::kStop);
  EXPECT_EQ(fc.tick(kT0 + 5000 * kMs)->kind, CommandKind::kStop);
  EXPECT_EQ(fc.stats().watchdog_commands, 4u);
}

TEST_F(Flying, AFarFutureStampIsRejectedAndDoesNotBlockLaterStates) {
  graph::VehicleState wild = state_at(kAt, std::numeric_limits<std::int64_t>::max());
  EXPECT_EQ(command(wild, kT0 + 20 * kMs).kind, CommandKind::kSafeLevel);
  wild.time.stamp_ns = std::numeric_limits<std::int64_t>::min();
  EXPECT_EQ(command(wild, kT0 + 25 * kMs).kind, CommandKind::kSafeLevel);
  EXPECT_EQ(command(state_at(kAt, kT0 + 30 * kMs), kT0 + 30 * kMs).kind, CommandKind::kFly);
  EXPECT_EQ(fc.stats().stale_states, 2u);
}

TEST(FlightControllerStartUp, WithoutAGoalOrBeforeFlyingMotorsStayOff) {
  FlightController fc(test::shipped(), kVehicle);
  EXPECT_EQ(fc.tick(kT0)->kind, CommandKind::kStop) << "no state yet";
  const auto c = fc.on_state(state_at({0.0, 0.0, 0.017}, kT0 + 10 * kMs), kT0 + 10 * kMs);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->kind, CommandKind::kStop) << "no goal, not airborne: no spin-up on the ground";
  // Not latched: the goal that arrives later (with an older stamp, as durable delivery may) flies.
  ASSERT_TRUE(arrives(fc, goal_at(kAt, GoalMode::kHover, kT0 - 60'000 * kMs)));
  EXPECT_EQ(fc.on_state(state_at({0.0, 0.0, 0.017}, kT0 + 20 * kMs), kT0 + 20 * kMs)->kind, CommandKind::kFly);
}

}  // namespace
}  // namespace pogo::controller
