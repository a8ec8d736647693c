#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "closed_loop_test_support.hpp"
#include "controller_test_support.hpp"
#include "pogo/model/quad_plant.hpp"

namespace pogo::controller {
namespace {

using test::arrives;

using control::Phase;
using test::FirmwareStandIn;
using test::shipped_study;
using graph::CommandKind;
using graph::GoalMode;
using test::kMs;
using test::kT0;
using test::kVehicle;

struct Step {
  graph::VehicleState state;
  graph::ControlCommand command;
  Eigen::Vector3d position_m;
};

// The core flying the project's plant at 1 kHz, fed the plant's states as the estimator would.
std::vector<Step> fly(GoalMode mode, double seconds, std::uint64_t seed) {
  const sim::QuadStudy study = shipped_study();
  const double dt_s = study.scenario.dt_s;
  const Eigen::Vector3d goal = study.scenario.goal_m;
  model::QuadPlant plant(study.vehicle, study.scenario.integrator, seed);
  model::RigidState start;
  start.position_m = study.scenario.start_m;  // below the goal: it climbs, settles, then drops
  plant.reset(start);
  FirmwareStandIn firmware(study, 0.0);
  FlightController fc(test::shipped(), kVehicle);
  EXPECT_TRUE(arrives(fc, test::goal_at(goal, mode, kT0)));
  std::vector<Step> out;
  const auto n = static_cast<long>(seconds / dt_s);
  for (long k = 1; k <= n; ++k) {
    const std::int64_t now = kT0 + k * kMs;
    const model::RigidState rs = plant.state();
    graph::VehicleState s;
    s.vehicle_id = kVehicle;
    s.time = {now, now, static_cast<std::uint32_t>(k)};
    s.position_m = rs.position_m;
    s.velocity_mps = rs.velocity_mps;
    s.attitude = rs.attitude;
    s.angular_velocity_radps = rs.angular_velocity_radps;
    s.validity = graph::StateValidity::kValid;
    const auto c = fc.on_state(s, now);
    EXPECT_TRUE(c.has_value());
    if (!c) break;
    out.push_back({s, *c, rs.position_m});
    plant.step(firmware.rotors(rs, *c, dt_s), dt_s);
    EXPECT_FALSE(plant.crashed()) << "at " << k << " ms";
    if (plant.crashed()) break;
  }
  return out;
}

std::vector<Phase> phase_changes(const std::vector<Step>& run) {
  std::vector<Phase> out;
  for (const Step& s : run) {
    if (out.empty() || out.back() != s.command.phase) out.push_back(s.command.phase);
  }
  return out;
}

TEST(BounceClosedLoop, OneBounceRunsThroughEveryPhaseOnThePlant) {
  const std::vector<Step> run = fly(GoalMode::kBounce, 3.0, 1);
  const std::vector<Phase> phases = phase_changes(run);
  ASSERT_GE(phases.size(), 6u);
  const std::vector<Phase> one_bounce{Phase::kHover, Phase::kDescend, Phase::kCompression,
                                      Phase::kRebound, Phase::kAscend, Phase::kHover};
  EXPECT_EQ(std::vector<Phase>(phases.begin(), phases.begin() + 6), one_bounce);
  for (const Step& s : run) {
    EXPECT_EQ(s.command.kind, CommandKind::kFly);
    if (s.command.phase == Phase::kDescend || s.command.phase == Phase::kCompression) {
      EXPECT_EQ(s.command.thrust_n, test::shipped().bhc.descend_thrust_n);
      EXPECT_EQ(s.command.roll_rad, 0.0);
      EXPECT_EQ(s.command.pitch_rad, 0.0);
    }
  }
  double lowest = 1.0;
  for (const Step& s : run) lowest = std::min(lowest, s.position_m.z());
  EXPECT_LT(lowest, test::shipped().bhc.rest_length_m) << "the spring was compressed";
}

TEST(BounceClosedLoop, HoverHoldsTheGoal) {
  const std::vector<Step> run = fly(GoalMode::kHover, 3.0, 1);
  ASSERT_EQ(run.size(), 3000u);
  for (const Step& s : run) EXPECT_EQ(s.command.phase, Phase::kHover);
  EXPECT_LT((run.back().position_m - shipped_study().scenario.goal_m).norm(), 0.02);
}

TEST(BounceClosedLoop, ARecordedRunReplaysBitIdentically) {
  const std::vector<Step> run = fly(GoalMode::kBounce, 2.0, 3);
  FlightController replay(test::shipped(), kVehicle);
  ASSERT_TRUE(arrives(replay, test::goal_at(shipped_study().scenario.goal_m, GoalMode::kBounce, kT0)));
  for (const Step& recorded : run) {
    const auto c = replay.on_state(recorded.state, recorded.state.time.stamp_ns);
    ASSERT_TRUE(c.has_value());
    const graph::ControlCommand& a = recorded.command;
    ASSERT_EQ(c->kind, a.kind);
    ASSERT_EQ(c->phase, a.phase);
    ASSERT_EQ(c->thrust_n, a.thrust_n);
    ASSERT_EQ(c->roll_rad, a.roll_rad);
    ASSERT_EQ(c->pitch_rad, a.pitch_rad);
    ASSERT_EQ(c->yaw_rad, a.yaw_rad);
    ASSERT_EQ(c->yaw_rate_radps, a.yaw_rate_radps);
    ASSERT_EQ(c->time.stamp_ns, a.time.stamp_ns);
    ASSERT_EQ(c->time.mocap_frame, a.time.mocap_frame);
  }
}

}  // namespace
}  // namespace pogo::controller
