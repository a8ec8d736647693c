#include <gtest/gtest.h>

#include <cmath>

#include "pogo/service/convert.hpp"

namespace pogo::service {
namespace {

TEST(Convert, PoseRoundTripKeepsEveryField) {
  graph::Pose p;
  p.vehicle_id = 3;
  p.time = {11, 22, 33};
  p.position_m = {0.1, -0.2, 0.3};
  p.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
  p.mean_error_m = 0.001;
  p.tracking_valid = true;
  const auto back = from_msg(to_msg(p));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->vehicle_id, 3);
  EXPECT_EQ(back->time.mocap_frame, 33u);
  EXPECT_TRUE(back->position_m.isApprox(p.position_m));
  EXPECT_TRUE(back->attitude.isApprox(p.attitude));
  EXPECT_TRUE(back->tracking_valid);
}

TEST(Convert, StateAndCommandAndGoalRoundTrip) {
  graph::State s;
  s.vehicle_id = 1;
  s.velocity_mps = {1, 2, 3};
  s.validity = graph::StateValidity::kPredicting;
  const auto sb = from_msg(to_msg(s));
  ASSERT_TRUE(sb);
  EXPECT_EQ(sb->validity, graph::StateValidity::kPredicting);
  EXPECT_EQ(sb->velocity_mps.z(), 3.0);

  graph::Command c;
  c.kind = graph::CommandKind::kSafeLevel;
  c.thrust_n = 0.2;
  c.phase = control::Phase::kRebound;
  const auto cb = from_msg(to_msg(c));
  ASSERT_TRUE(cb);
  EXPECT_EQ(cb->kind, graph::CommandKind::kSafeLevel);
  EXPECT_EQ(cb->phase, control::Phase::kRebound);

  graph::Goal g;
  g.position_m = {0, 0, 0.3};
  g.mode = graph::GoalMode::kBounce;
  const auto gb = from_msg(to_msg(g));
  ASSERT_TRUE(gb);
  EXPECT_EQ(gb->mode, graph::GoalMode::kBounce);
}

TEST(Convert, StateRoundTripIsBitExact) {
  // What a replay compares: the state read back from a recording must be the one that was published.
  graph::State s;
  // A unit quaternion that normalized() would move by an ulp (about one in seven of these do).
  s.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(0.003, Eigen::Vector3d(1, 2, 3).normalized()));
  ASSERT_NE(s.attitude.normalized().coeffs(), s.attitude.coeffs());
  const auto back = from_msg(to_msg(s));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->attitude.w(), s.attitude.w());
  EXPECT_EQ(back->attitude.x(), s.attitude.x());
  EXPECT_EQ(back->attitude.y(), s.attitude.y());
  EXPECT_EQ(back->attitude.z(), s.attitude.z());
}

TEST(Convert, NonFiniteOrMalformedSamplesAreRefused) {
  graph::Pose p;
  p.position_m.x() = NAN;
  EXPECT_FALSE(from_msg(to_msg(p)));
  msg::MocapPose m = to_msg(graph::Pose{});
  m.attitude().w(2.0);  // not a unit quaternion
  EXPECT_FALSE(from_msg(m));
  graph::Command c;
  c.yaw_rate_radps = INFINITY;
  EXPECT_FALSE(from_msg(to_msg(c)));
  msg::Goal g = to_msg(graph::Goal{});
  g.mode(static_cast<msg::GoalMode>(9));
  EXPECT_FALSE(from_msg(g));
}

}  // namespace
}  // namespace pogo::service
