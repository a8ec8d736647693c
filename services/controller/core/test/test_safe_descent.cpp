// The safe level after a loss of state, on the project's plant: the controller's dead reckoning puts the motors
// off at touchdown, with the spring compressed, not in the air after the rebound (which a fixed 1 s safe level
// did from a 0.3 m hover, about 0.12 m up).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "closed_loop_test_support.hpp"
#include "controller_test_support.hpp"
#include "pogo/model/quad_plant.hpp"

namespace pogo::controller {
namespace {

using test::arrives;

using graph::CommandKind;
using graph::GoalMode;
using test::kMs;
using test::kS;
using test::kT0;
using test::kVehicle;

/// kPredictedThenInvalid: as the estimator does when the mocap goes, 0.1 s of predicted states (here exact), then
/// invalid ones.
enum class Loss { kNoStates, kInvalidStates, kPredictedThenInvalid };
/// When the state goes: after 3 s of hover; in the BHC's descent below 0.15 m; as the vehicle climbs off the spring
/// (the BHC's ascent, above 4 cm and rising).
enum class LossAt { kHover, kDescent, kAscent };

struct Outcome {
  std::optional<double> first_contact_s;  ///< after the loss
  std::optional<double> motors_off_s;     ///< after the loss
  double z_at_motors_off_m = -1.0;
  double highest_after_off_m = 0.0;
};

// Hovers (or bounces) at goal_z_m on the plant with the shipped controller; from the loss on, the controller gets
// no states (its watchdog ticks every ms) or invalid ones, at `at`.
Outcome lose_state(double goal_z_m, Loss loss, LossAt at = LossAt::kHover) {
  const bool bouncing = at != LossAt::kHover;
  const sim::QuadStudy study = test::shipped_study();
  const double dt_s = study.scenario.dt_s;
  model::QuadPlant plant(study.vehicle, study.scenario.integrator, 1);
  model::RigidState start;
  start.position_m = {0.0, 0.0, goal_z_m};
  plant.reset(start);
  test::FirmwareStandIn firmware(study, 0.0);
  FlightController fc(test::shipped(), kVehicle);
  EXPECT_TRUE(arrives(fc, test::goal_at({0.0, 0.0, goal_z_m}, bouncing ? GoalMode::kBounce : GoalMode::kHover, kT0)));
  graph::ControlCommand last;
  std::optional<long> lost_at;
  Outcome out;
  for (long k = 1; k <= 8000; ++k) {
    const std::int64_t now = kT0 + k * kMs;
    const model::RigidState rs = plant.state();
    const bool due = at == LossAt::kHover     ? k == 3000
                     : at == LossAt::kDescent ? fc.phase() == control::Phase::kDescend && rs.position_m.z() < 0.15
                                              : fc.phase() == control::Phase::kAscend && rs.position_m.z() > 0.04 &&
                                                    rs.velocity_mps.z() > 0.0;
    if (!lost_at && due) lost_at = k;
    graph::VehicleState s;
    s.vehicle_id = kVehicle;
    s.time = {now, now - 3 * kMs, static_cast<std::uint32_t>(k)};
    s.position_m = rs.position_m;
    s.velocity_mps = rs.velocity_mps;
    s.attitude = rs.attitude;
    s.angular_velocity_radps = rs.angular_velocity_radps;
    s.validity = graph::StateValidity::kValid;
    std::optional<graph::ControlCommand> c;
    if (!lost_at) {
      c = fc.on_state(s, now);
    } else if (loss == Loss::kPredictedThenInvalid && k - *lost_at < 100) {
      s.validity = graph::StateValidity::kPredicting;
      c = fc.on_state(s, now);
    } else if (loss != Loss::kNoStates) {
      s.validity = graph::StateValidity::kInvalid;
      c = fc.on_state(s, now);
    } else {
      c = fc.tick(now);
    }
    if (c) last = *c;
    const double since_s = lost_at ? static_cast<double>(k - *lost_at) * 1e-3 : -1.0;
    if (lost_at && plant.contact().in_contact && !out.first_contact_s) out.first_contact_s = since_s;
    if (lost_at && last.kind == CommandKind::kStop) {
      if (!out.motors_off_s) {
        out.motors_off_s = since_s;
        out.z_at_motors_off_m = rs.position_m.z();
      }
      out.highest_after_off_m = std::max(out.highest_after_off_m, rs.position_m.z());
    }
    plant.step(firmware.rotors(rs, last, dt_s), dt_s);
  }
  return out;
}

// within_s: how close to touchdown_delay_s after the plant's touchdown the motors go off (the prediction's error).
void expect_motors_off_at_touchdown(const Outcome& o, double highest_m, double within_s = 0.005) {
  ASSERT_TRUE(o.first_contact_s.has_value());
  ASSERT_TRUE(o.motors_off_s.has_value());
  const double delay_s = test::shipped().safety.touchdown_delay_s;
  EXPECT_NEAR(*o.motors_off_s, *o.first_contact_s + delay_s, within_s);
  EXPECT_LT(o.z_at_motors_off_m, test::shipped().bhc.rest_length_m) << "the spring is compressed";
  EXPECT_LT(o.highest_after_off_m, highest_m) << "only the spring's unpowered rebound";
}

TEST(SafeDescent, FromAHoverAtPointThreeMetresTheMotorsGoOffAtTouchdown) {
  const Outcome o = lose_state(0.3, Loss::kNoStates);
  expect_motors_off_at_touchdown(o, 0.04);
  EXPECT_NEAR(*o.first_contact_s, 0.79, 0.02);  // 50 ms of watchdog, then 0.743 s of sinking
}

TEST(SafeDescent, InvalidStatesGiveTheSameLanding) {
  expect_motors_off_at_touchdown(lose_state(0.3, Loss::kInvalidStates), 0.04);
}

TEST(SafeDescent, FromOneMetreTheSinkIsLongerThanASecond) {
  const Outcome o = lose_state(1.0, Loss::kNoStates);
  expect_motors_off_at_touchdown(o, 0.08);
  EXPECT_GT(*o.motors_off_s, 1.0);
}

TEST(SafeDescent, ALossInTheBouncesDescentStopsAtItsTouchdown) {
  // Falling fast under the descent thrust when the state goes: the touchdown comes within a few frames, and what
  // is left is the spring's rebound of the drop itself.
  const Outcome o = lose_state(0.3, Loss::kNoStates, LossAt::kDescent);
  expect_motors_off_at_touchdown(o, 0.12);
  EXPECT_LT(*o.first_contact_s, 0.2);
}

TEST(SafeDescent, ALossAsTheVehicleClimbsOffTheSpringStopsAtTheTouchdownAfterItComesDown) {
  // Rising when the state goes: the safe level lets it climb on and come back down, and the motors go off at that
  // touchdown, not in the air on the way up (the fault campaign's 8.5 cm).
  // Its 2.2 s of climb and sink are predicted to 8 ms: still inside the spring's compression (a quarter period of
  // 33 g on 395 N/m is 14 ms).
  const Outcome o = lose_state(0.3, Loss::kNoStates, LossAt::kAscent);
  expect_motors_off_at_touchdown(o, 0.12, 0.010);
  EXPECT_GT(*o.motors_off_s, 1.0) << "it climbed on first";
  EXPECT_LT(o.z_at_motors_off_m, 0.05);
}

TEST(SafeDescent, InvalidStatesInTheClimbGiveTheSameLanding) {
  expect_motors_off_at_touchdown(lose_state(0.3, Loss::kInvalidStates, LossAt::kAscent), 0.12, 0.010);
}

TEST(SafeDescent, AMocapLossInTheClimbPredictedThenInvalidStopsAtTheTouchdownToo) {
  // The fault campaign's case: the mocap gone as the vehicle rose at 6 cm, its motors had been cut at 8.5 cm.
  const Outcome o = lose_state(0.3, Loss::kPredictedThenInvalid, LossAt::kAscent);
  expect_motors_off_at_touchdown(o, 0.12, 0.010);
  EXPECT_LT(o.z_at_motors_off_m, 0.05);
}

}  // namespace
}  // namespace pogo::controller
