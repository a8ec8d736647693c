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

enum class Loss { kNoStates, kInvalidStates };

struct Outcome {
  std::optional<double> first_contact_s;  ///< after the loss
  std::optional<double> motors_off_s;     ///< after the loss
  double z_at_motors_off_m = -1.0;
  double highest_after_off_m = 0.0;
};

// Hovers (or bounces) at goal_z_m on the plant with the shipped controller; from the loss on, the controller gets
// no states (its watchdog ticks every ms) or invalid ones. With mid_descent, the loss comes in the BHC's descent
// below 0.15 m instead of after 3 s of hover.
Outcome lose_state(double goal_z_m, Loss loss, bool mid_descent) {
  const sim::QuadStudy study = test::shipped_study();
  const double dt_s = study.scenario.dt_s;
  model::QuadPlant plant(study.vehicle, study.scenario.integrator, 1);
  model::RigidState start;
  start.position_m = {0.0, 0.0, goal_z_m};
  plant.reset(start);
  test::FirmwareStandIn firmware(study, 0.0);
  FlightController fc(test::shipped(), kVehicle);
  EXPECT_TRUE(arrives(fc, test::goal_at({0.0, 0.0, goal_z_m}, mid_descent ? GoalMode::kBounce : GoalMode::kHover, kT0)));
  graph::ControlCommand last;
  std::optional<long> lost_at;
  Outcome out;
  for (long k = 1; k <= 8000; ++k) {
    const std::int64_t now = kT0 + k * kMs;
    const model::RigidState rs = plant.state();
    if (!lost_at && (mid_descent ? fc.phase() == control::Phase::kDescend && rs.position_m.z() < 0.15 : k == 3000)) lost_at = k;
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
    } else if (loss == Loss::kInvalidStates) {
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

void expect_motors_off_at_touchdown(const Outcome& o, double highest_m) {
  ASSERT_TRUE(o.first_contact_s.has_value());
  ASSERT_TRUE(o.motors_off_s.has_value());
  const double delay_s = test::shipped().safety.touchdown_delay_s;
  // Off within 5 ms of touchdown_delay_s after the plant's touchdown: the prediction is that close.
  EXPECT_NEAR(*o.motors_off_s, *o.first_contact_s + delay_s, 0.005);
  EXPECT_LT(o.z_at_motors_off_m, test::shipped().bhc.rest_length_m) << "the spring is compressed";
  EXPECT_LT(o.highest_after_off_m, highest_m) << "only the spring's unpowered rebound";
}

TEST(SafeDescent, FromAHoverAtPointThreeMetresTheMotorsGoOffAtTouchdown) {
  const Outcome o = lose_state(0.3, Loss::kNoStates, false);
  expect_motors_off_at_touchdown(o, 0.04);
  EXPECT_NEAR(*o.first_contact_s, 0.79, 0.02);  // 50 ms of watchdog, then 0.743 s of sinking
}

TEST(SafeDescent, InvalidStatesGiveTheSameLanding) {
  expect_motors_off_at_touchdown(lose_state(0.3, Loss::kInvalidStates, false), 0.04);
}

TEST(SafeDescent, FromOneMetreTheSinkIsLongerThanASecond) {
  const Outcome o = lose_state(1.0, Loss::kNoStates, false);
  expect_motors_off_at_touchdown(o, 0.08);
  EXPECT_GT(*o.motors_off_s, 1.0);
}

TEST(SafeDescent, ALossInTheBouncesDescentStopsAtItsTouchdown) {
  // Falling fast under the descent thrust when the state goes: the touchdown comes within a few frames, and what
  // is left is the spring's rebound of the drop itself.
  const Outcome o = lose_state(0.3, Loss::kNoStates, true);
  expect_motors_off_at_touchdown(o, 0.12);
  EXPECT_LT(*o.first_contact_s, 0.2);
}

}  // namespace
}  // namespace pogo::controller
