#include "pogo/view/scene.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace {

using namespace pogo;

graph::VehicleState state(std::uint16_t id, std::int64_t stamp_ns, Eigen::Vector3d r) {
  graph::VehicleState s;
  s.vehicle_id = id;
  s.time.stamp_ns = stamp_ns;
  s.position_m = r;
  s.validity = graph::StateValidity::kValid;
  return s;
}

view::ViewParams params() {
  view::ViewParams p;
  p.stick_rest_length_m = 0.018;
  p.stick_min_length_m = 0.004;
  p.trail_s = 1.0;
  p.scene_rate_hz = 1000.0;
  return p;
}

const foxglove::msg::SceneEntity* entity(const foxglove::msg::SceneUpdate& u, std::string_view id) {
  for (const auto& e : u.entities) {
    if (e.id == id) return &e;
  }
  return nullptr;
}

TEST(Scene, TheStickIsFreeInTheAirAndShortensOnTheFloorToItsStop) {
  const auto p = params();
  EXPECT_DOUBLE_EQ(view::stick_length_m(state(1, 0, {0, 0, 0.3}), p), 0.018);
  EXPECT_NEAR(view::stick_length_m(state(1, 0, {0, 0, 0.010}), p), 0.010, 1e-12);
  EXPECT_DOUBLE_EQ(view::stick_length_m(state(1, 0, {0, 0, 0.001}), p), 0.004);
  auto tilted = state(1, 0, {0, 0, 0.012});
  tilted.attitude = Eigen::AngleAxisd(M_PI / 3.0, Eigen::Vector3d::UnitX());  // b3 . e3 = 0.5
  EXPECT_NEAR(view::stick_length_m(tilted, p), 0.018, 1e-12);
  tilted.position_m.z() = 0.006;
  EXPECT_NEAR(view::stick_length_m(tilted, p), 0.012, 1e-12);
  auto on_its_side = state(1, 0, {0, 0, 0.01});
  on_its_side.attitude = Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitY());
  EXPECT_DOUBLE_EQ(view::stick_length_m(on_its_side, p), 0.018);
}

TEST(Scene, EachStateGivesItsVehiclesFrameAndSceneStampedWithTheState) {
  view::SceneBuilder b(params());
  auto s = state(3, 2'500'000'001, {0.1, -0.2, 0.3});
  s.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()));
  const auto out = b.on_state(s);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].topic, view::kTransformsTopic);
  EXPECT_EQ(out[1].topic, view::kSceneTopic);
  for (const auto& m : out) {
    EXPECT_EQ(m.stamp_ns, 2'500'000'001);
    EXPECT_EQ(m.instance, "3");
    ASSERT_GE(m.cdr.size(), 4u);
    EXPECT_EQ(m.cdr[1], 0x01);  // CDR_LE
  }
  const auto scene = b.scene(s);
  const auto* body = entity(scene, "vehicle/3");
  ASSERT_NE(body, nullptr);
  EXPECT_EQ(body->frame_id, view::vehicle_frame(3));
  EXPECT_TRUE(body->frame_locked);
  EXPECT_EQ(body->timestamp.sec, 2u);
  EXPECT_EQ(body->timestamp.nsec, 500'000'001u);
  EXPECT_EQ(entity(scene, "goal/3"), nullptr);  // no goal in force yet
}

TEST(Scene, TheGoalInForceIsDrawnWithItsHeightAndMode) {
  view::SceneBuilder b(params());
  graph::Goal g;
  g.vehicle_id = 2;
  g.position_m = {0.5, 0.0, 0.4};
  g.mode = graph::GoalMode::kBounce;
  b.on_goal(g);
  const auto scene = b.scene(state(2, 1, {0, 0, 0.1}));
  const auto* goal = entity(scene, "goal/2");
  ASSERT_NE(goal, nullptr);
  EXPECT_EQ(goal->frame_id, "world");
  ASSERT_EQ(goal->texts.size(), 1u);
  EXPECT_EQ(goal->texts[0].text, "bounce from 0.40 m");
  ASSERT_EQ(goal->spheres.size(), 1u);
  EXPECT_DOUBLE_EQ(goal->spheres[0].pose.position.z, 0.4);
  EXPECT_EQ(entity(b.scene(state(1, 1, {0, 0, 0.1})), "goal/1"), nullptr);  // another vehicle's goal is its own
}

TEST(Scene, TheTrailKeepsTheLastSecondsByStampAndRestartsWhenTimeGoesBack) {
  view::SceneBuilder b(params());
  for (int i = 0; i <= 120; ++i) b.on_state(state(1, i * 16'666'667LL, {0.0, 0.0, 0.001 * i}));
  const auto scene = b.scene(state(1, 120 * 16'666'667LL, {0, 0, 0.12}));
  const auto* trail = entity(scene, "trail/1");
  ASSERT_NE(trail, nullptr);
  ASSERT_EQ(trail->lines.size(), 1u);
  EXPECT_EQ(trail->lines[0].points.size(), 60u);  // 1 s at 60 Hz (60 intervals of 16.666667 ms are 20 ns more)
  EXPECT_DOUBLE_EQ(trail->lines[0].points.back().z, 0.12);
  b.on_state(state(1, 5, {0, 0, 0.2}));  // a replay from its start
  EXPECT_EQ(entity(b.scene(state(1, 5, {0, 0, 0.2})), "trail/1"), nullptr);
}

TEST(Scene, EachVehiclesSceneIsDrawnAtMostAtTheSceneRateItsFrameAtEveryState) {
  auto p = params();
  p.scene_rate_hz = 20.0;  // every 50 ms: every third state at 60 Hz
  view::SceneBuilder b(p);
  int scenes = 0, frames = 0, other = 0;
  for (int i = 0; i < 60; ++i) {
    for (const auto& m : b.on_state(state(1, i * 16'666'667LL, {0, 0, 0.3}))) (m.topic == view::kSceneTopic ? scenes : frames)++;
    for (const auto& m : b.on_state(state(2, i * 16'666'667LL, {0, 0, 0.3}))) other += m.topic == view::kSceneTopic;
  }
  EXPECT_EQ(frames, 60);
  EXPECT_EQ(scenes, 20);
  EXPECT_EQ(other, 20);  // each vehicle its own
}

TEST(Scene, ANonFinitePositionIsLeftOutOfTheTrail) {
  view::SceneBuilder b(params());
  b.on_state(state(1, 1, {0, 0, 0.1}));
  b.on_state(state(1, 2, {0, 0, std::nan("")}));
  b.on_state(state(1, 3, {0, 0, 0.2}));
  const auto* trail = entity(b.scene(state(1, 3, {0, 0, 0.2})), "trail/1");
  ASSERT_NE(trail, nullptr);
  EXPECT_EQ(trail->lines[0].points.size(), 2u);
}

TEST(Scene, ALogLineIsTheLogPanelsWithItsProcessAndStamp) {
  graph::ServiceLog line;
  line.instance = "controller";
  line.service = "pogo-controller";
  line.stamp_ns = 3'000'000'007;
  line.severity = graph::LogSeverity::kCritical;
  line.text = "x";
  const auto m = view::log_line(line);
  EXPECT_EQ(m.topic, view::kLogTopic);
  EXPECT_EQ(m.stamp_ns, 3'000'000'007);
  EXPECT_EQ(m.instance, "controller");
  foxglove::msg::Log expected;
  expected.timestamp = {3, 7};
  expected.level = foxglove::msg::LogLevel::kFatal;
  expected.message = "x";
  expected.name = "controller";
  expected.file = "pogo-controller";
  EXPECT_EQ(m.cdr, foxglove::msg::encode(expected));
}

TEST(Scene, ParamsOutOfRangeAreRefusedNamingTheField) {
  auto p = params();
  p.stick_min_length_m = 0.02;
  try {
    view::SceneBuilder b(p);
    FAIL() << "accepted a stop below the free length";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("stick_min_length_m"), std::string::npos);
  }
  p = params();
  p.world_frame = "";
  EXPECT_THROW(view::SceneBuilder{p}, std::invalid_argument);
}

}  // namespace
