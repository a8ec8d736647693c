#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "pogo/config/param_file.hpp"
#include "pogo/estimator/estimator.hpp"
#include "pogo/controller/flight_controller.hpp"
#include "pogo/graph/service_names.hpp"
#include "pogo/replay/replay.hpp"

namespace pogo::replay {
namespace {

using graph::StampNs;

estimator::EstimatorParams estimator_params() {
  auto file = config::ParamFile::load(POGO_DEPLOY_DIR "/estimator.yaml");
  return estimator::load_estimator_params(file.root().section("estimator"));
}

controller::Params controller_params(const std::vector<std::string>& overrides = {}) {
  auto file = config::ParamFile::load(POGO_DEPLOY_DIR "/controller.yaml");
  file.set_all(overrides);
  return controller::load_params(file);
}

// A run as the services make it: poses of two vehicles at 60 Hz with a gap (the watchdogs speak),
// the estimator answering each pose a little later, the controller each state, goals in between.
struct Recorded {
  std::vector<graph::MocapPose> poses;
  std::vector<graph::VehicleState> states;
  std::vector<graph::Goal> goals;
  std::vector<graph::ControlCommand> commands;
  std::vector<graph::RadioTelemetry> telemetry;
  std::vector<graph::ClockOffset> clock;  ///< the controller's measures of the estimator's clock
};

constexpr int kDrainedAt = 170;  ///< vehicle 2's battery reads 2.5 V from this frame: the controller lands it, then stops it

constexpr StampNs kT0 = 1'700'000'000'000'000'000;
constexpr StampNs kPeriodNs = 16'666'667;

/// With `restart_at` the estimator and the controller services are restarted just before that frame:
/// fresh cores, and each new controller resuming the latest goal of its vehicle from its goal store (and
/// publishing it as a goal in force of origin kRestored, as the service does). Every frame brings each vehicle's
/// battery reading first; vehicle 2's cell is drained from kDrainedAt on, and the controller's own land goal is
/// published as the goal in force (origin kSafety), as the service does.
Recorded make_run(const controller::Params& fc_params, std::optional<int> restart_at = std::nullopt) {
  Recorded run;
  std::optional<estimator::Estimator> est(std::in_place, estimator_params());
  std::map<graph::VehicleId, controller::FlightController> ctl;
  const auto start_controllers = [&] {
    ctl.clear();
    for (graph::VehicleId v : {graph::VehicleId{1}, graph::VehicleId{2}}) ctl.emplace(v, controller::FlightController(fc_params, v));
  };
  const StampNs t0 = kT0;
  // The controller measures the estimator's clock (0.4 ms ahead) soon after each start, as its service does, and
  // publishes what it measured: no take-off without it.
  const auto measure = [&](StampNs t) {
    graph::ClockOffset o;
    o.service = std::string(graph::kControllerService);
    o.peer = std::string(graph::kEstimatorService);
    o.stamp_ns = t;
    o.offset_ns = 400'000;
    o.round_trip_ns = 150'000;
    run.clock.push_back(o);
    for (auto& [v, c] : ctl) c.on_clock(o);
  };
  start_controllers();
  measure(t0 - 20'000'000);
  const auto goal = [&](graph::VehicleId v, StampNs t, graph::GoalMode mode) {
    graph::Goal g;
    g.vehicle_id = v;
    g.stamp_ns = t;
    g.position_m = {0.1 * v, 0.0, 0.5};
    g.mode = mode;
    run.goals.push_back(g);
    ctl.at(v).on_goal(g, g.stamp_ns);
  };
  const auto answer = [&](const graph::VehicleState& s, StampNs now) {
    run.states.push_back(s);
    if (auto c = ctl.at(s.vehicle_id).on_state(s, now)) run.commands.push_back(*c);
    if (auto own = ctl.at(s.vehicle_id).take_own_goal()) run.goals.push_back(*own);
  };
  const auto battery = [&](graph::VehicleId v, StampNs t, double vbat_v) {
    graph::RadioTelemetry r;
    r.vehicle_id = v;
    r.stamp_ns = t;
    r.vbat_v = vbat_v;
    r.has_vbat = true;
    run.telemetry.push_back(r);
    ctl.at(v).on_telemetry(r, r.stamp_ns);
  };
  for (graph::VehicleId v : {graph::VehicleId{1}, graph::VehicleId{2}}) battery(v, t0 - 10'000'000, 4.0);
  goal(1, t0, graph::GoalMode::kHover);
  goal(2, t0 + 1000, graph::GoalMode::kHover);
  for (int k = 0; k < 240; ++k) {
    const StampNs t = t0 + static_cast<StampNs>(k) * kPeriodNs;
    if (k == 120) goal(1, t - 5'000'000, graph::GoalMode::kBounce);
    if (restart_at && k == *restart_at) {
      est.emplace(estimator_params());
      start_controllers();
      measure(t - 500'000);  // just after the run began (1 ms before the frame)
      for (auto& [v, c] : ctl) {
        const auto latest = std::find_if(run.goals.rbegin(), run.goals.rend(), [&](const graph::Goal& g) { return g.vehicle_id == v; });
        if (latest == run.goals.rend()) continue;
        graph::Goal restored = *latest;
        restored.origin = graph::GoalOrigin::kRestored;
        EXPECT_TRUE(c.on_goal(restored, restored.stamp_ns));
        run.goals.push_back(restored);
      }
    }
    for (graph::VehicleId v : {graph::VehicleId{1}, graph::VehicleId{2}}) battery(v, t, v == 2 && k >= kDrainedAt ? 2.5 : 4.0);
    if (k >= 150 && k < 160) {  // mocap gap: the estimator's watchdog predicts, the controller's stands in
      for (const auto& s : est->tick(t + 200'000)) answer(s, t + 300'000);
      for (auto& [v, c] : ctl) {
        if (auto cmd = c.tick(t + 400'000)) run.commands.push_back(*cmd);
      }
      continue;
    }
    for (graph::VehicleId v : {graph::VehicleId{1}, graph::VehicleId{2}}) {
      graph::MocapPose p;
      p.vehicle_id = v;
      p.time = {t, t, static_cast<std::uint32_t>(k), t};
      const double s = static_cast<double>(k) / 60.0;
      p.position_m = {0.1 * v + 0.01 * std::sin(s), 0.02 * std::cos(3 * s), 0.4 + 0.1 * s / 4.0};
      p.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(0.05 * std::sin(2 * s), Eigen::Vector3d::UnitX()));
      p.tracking_valid = true;
      run.poses.push_back(p);
      const StampNs now = t + 50'000 + v * 1000;
      answer(est->on_pose(p, now), now + 30'000);
    }
  }
  return run;
}

TEST(Replay, UnchangedCoresReproduceEveryOutputBitForBit) {
  const auto params = controller_params();
  const Recorded run = make_run(params);
  ASSERT_GT(run.commands.size(), 400u);

  const Comparison est = replay_estimator(estimator_params(), run.poses, run.states);
  EXPECT_EQ(est.compared(), run.states.size());
  EXPECT_TRUE(est.bit_identical());

  const Comparison ctl = replay_controller(params, run.states, run.goals, run.commands, {}, run.telemetry, run.clock);
  EXPECT_EQ(ctl.compared(), run.commands.size());
  EXPECT_TRUE(ctl.bit_identical());
  for (const auto& [name, d] : ctl.fields()) EXPECT_EQ(d.differing, 0u) << name;
}

TEST(Replay, TheBatteryDecisionsAreMadeAgainFromTheRecordedTelemetry) {
  const auto params = controller_params();
  const Recorded run = make_run(params);
  const auto own = std::find_if(run.goals.begin(), run.goals.end(), [](const graph::Goal& g) { return g.origin == graph::GoalOrigin::kSafety; });
  ASSERT_NE(own, run.goals.end()) << "vehicle 2 was landed by its controller";
  EXPECT_EQ(own->vehicle_id, 2);
  EXPECT_EQ(run.commands.back().kind, graph::CommandKind::kStop) << "and stopped at the critical voltage";
  EXPECT_TRUE(replay_controller(params, run.states, run.goals, run.commands, {}, run.telemetry, run.clock).bit_identical());
  // Without the telemetry the replayed controller has no battery reading: it refuses the take-offs the recorded one flew.
  const Comparison blind = replay_controller(params, run.states, run.goals, run.commands);
  EXPECT_FALSE(blind.bit_identical());
  EXPECT_GT(blind.fields().at("kind").differing, 0u);
}

TEST(Replay, AChangedGainShowsWhereAndByHowMuchTheCommandsDiffer) {
  const Recorded run = make_run(controller_params());
  const Comparison ctl = replay_controller(controller_params({"position_gains.kp_pos_1ps2=[9.0, 9.0, 9.0]"}), run.states,
                                           run.goals, run.commands, {}, run.telemetry, run.clock);
  EXPECT_FALSE(ctl.bit_identical());
  EXPECT_EQ(ctl.inputs_missing(), 0u);
  EXPECT_GT(ctl.fields().at("thrust_n").differing, 0u);
  EXPECT_GT(ctl.fields().at("thrust_n").max_abs, 0.0);
  EXPECT_LT(ctl.fields().at("thrust_n").max_abs, 0.5);
  EXPECT_EQ(ctl.fields().at("time.mocap_frame").differing, 0u);  // same inputs, other outputs
}

TEST(Replay, AnInputTheRecordingLostIsCountedAndTheRunDiverges) {
  Recorded run = make_run(controller_params());
  run.poses.erase(run.poses.begin() + 40);
  const Comparison est = replay_estimator(estimator_params(), run.poses, run.states);
  EXPECT_EQ(est.inputs_missing(), 1u);
  EXPECT_FALSE(est.bit_identical());

  Recorded run2 = make_run(controller_params());
  run2.goals.erase(run2.goals.begin() + 2);  // the bounce goal
  const Comparison ctl = replay_controller(controller_params(), run2.states, run2.goals, run2.commands, {}, run2.telemetry, run2.clock);
  EXPECT_FALSE(ctl.bit_identical());
  EXPECT_GT(ctl.fields().at("goal_stamp_ns").differing, 0u);
}

TEST(Replay, ARecorderThatSubscribedLateSkipsTheFirstOutputsApartFromGaps) {
  Recorded run = make_run(controller_params());
  // The controller answered these states before the recorder's subscription to pogo/state matched.
  run.states.erase(run.states.begin(), run.states.begin() + 4);
  const Comparison ctl = replay_controller(controller_params(), run.states, run.goals, run.commands, {}, run.telemetry, run.clock);
  EXPECT_EQ(ctl.late_start_skipped(), 4u);
  EXPECT_EQ(ctl.inputs_missing(), 0u);
  EXPECT_EQ(ctl.compared(), run.commands.size() - 4);
  // In a hover the first states leave nothing the later commands depend on.
  EXPECT_TRUE(ctl.bit_identical());
}

TEST(Replay, ARestartedServiceIsReplayedAsAFreshCoreFromItsStart) {
  const auto params = controller_params();
  for (const int restart_at : {100, 130}) {  // in the hover, and while vehicle 1 bounces
    const Recorded run = make_run(params, restart_at);
    // Both runs as their ServiceStatus would give them: the first began before the recording, the
    // second 1 ms before frame `restart_at`.
    const std::vector<StampNs> runs{kT0 - 2'000'000'000, kT0 + restart_at * kPeriodNs - 1'000'000};

    const Comparison est = replay_estimator(estimator_params(), run.poses, run.states, runs);
    EXPECT_TRUE(est.bit_identical()) << restart_at;
    EXPECT_EQ(est.compared(), run.states.size());
    ASSERT_EQ(est.restarts().size(), 1u);
    EXPECT_EQ(est.restarts()[0], runs[1]);
    const Comparison ctl = replay_controller(params, run.states, run.goals, run.commands, runs, run.telemetry, run.clock);
    EXPECT_TRUE(ctl.bit_identical()) << restart_at;
    EXPECT_EQ(ctl.compared(), run.commands.size());
    EXPECT_EQ(ctl.restarts().size(), 1u);

    // Without the runs the replay carries the old core's state across the restart and differs.
    EXPECT_FALSE(replay_estimator(estimator_params(), run.poses, run.states).bit_identical()) << restart_at;
  }
}

// Only the restart is known (the first run began before any recorded status): the same outputs.
TEST(Replay, ARestartedControllerStartsFromTheGoalItRestored) {
  const auto params = controller_params();
  const Recorded run = make_run(params, 130);
  const std::vector<StampNs> runs{kT0 + 130 * kPeriodNs - 1'000'000};
  const Comparison ctl = replay_controller(params, run.states, run.goals, run.commands, runs, run.telemetry, run.clock);
  EXPECT_TRUE(ctl.bit_identical());
  for (const auto& [name, d] : ctl.fields()) EXPECT_EQ(d.differing, 0u) << name;
}

}  // namespace
}  // namespace pogo::replay
