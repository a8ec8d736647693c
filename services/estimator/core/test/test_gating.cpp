// Outlier gating and re-initialisation after consecutive rejections.
#include <gtest/gtest.h>

#include "estimator_test_support.hpp"

namespace pogo::estimator {
namespace {

/// Hovering still at (0, 0, 1) with a yaw of 0.3 rad.
test::Truth hover() {
  test::Truth t;
  t.position_m = {0.0, 0.0, 1.0};
  t.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  return t;
}

class Gating : public ::testing::Test {
 protected:
  graph::VehicleState feed(const graph::MocapPose& p) { return est.on_pose(p, p.time.stamp_ns); }
  void settle(int frames) {
    for (; frame < frames; ++frame) feed(mocap.pose(hover(), frame));
  }
  EstimatorParams params = test::shipped();
  Estimator est{params};
  test::Mocap mocap{params, 11};
  int frame = 0;
};

TEST_F(Gating, SingleHalfMetreOutlierIsRejected) {
  settle(60);
  graph::MocapPose outlier = mocap.pose(hover(), frame++);
  outlier.position_m.x() += 0.5;  // a reflection taken for a marker
  const auto s = feed(outlier);
  EXPECT_EQ(s.validity, graph::StateValidity::kPredicting);
  EXPECT_LT(s.position_m.x(), 0.002);
  settle(frame + 5);
  const auto after = feed(mocap.pose(hover(), frame++));
  EXPECT_EQ(after.validity, graph::StateValidity::kValid);
  EXPECT_LT((after.position_m - hover().position_m).norm(), 0.001);
  EXPECT_LT(after.velocity_mps.norm(), 0.05);
  const auto c = est.counters();
  EXPECT_EQ(c.gated, 1u);
  EXPECT_EQ(c.reinitialised, 0u);
  EXPECT_EQ(c.impacts, 0u);
}

TEST_F(Gating, ACentimetreGlitchIsGatedInFlightButPassesForABounceNearTheGround) {
  settle(60);
  graph::MocapPose glitch = mocap.pose(hover(), frame++);
  glitch.position_m.z() += 0.03;  // a marker swap
  feed(glitch);
  EXPECT_EQ(est.counters().gated, 1u);
  // At 5 cm the same jump is what a bounce looks like at 60 Hz: the price of not gating bounces.
  test::Truth low = hover();
  low.position_m.z() = 0.05;
  Estimator near(params);
  for (int k = 0; k < 60; ++k) near.on_pose(mocap.pose(low, k), test::frame_ns(k));
  glitch = mocap.pose(low, 60);
  glitch.position_m.z() += 0.03;
  near.on_pose(glitch, test::frame_ns(60));
  EXPECT_EQ(near.counters().gated, 0u);
  EXPECT_EQ(near.counters().impacts, 1u);
  // Half a metre is no bounce, even there.
  for (int k = 61; k < 90; ++k) near.on_pose(mocap.pose(low, k), test::frame_ns(k));
  glitch = mocap.pose(low, 90);
  glitch.position_m.x() += 0.5;
  near.on_pose(glitch, test::frame_ns(90));
  EXPECT_EQ(near.counters().gated, 1u);
}

TEST_F(Gating, FlippedAttitudeIsRejected) {
  settle(60);
  graph::MocapPose flipped = mocap.pose(hover(), frame++);
  // The classic mocap ambiguity of a symmetric marker set: the body seen yawed by half a turn.
  flipped.attitude = flipped.attitude * Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()));
  const auto s = feed(flipped);
  EXPECT_LT(test::angle_between(s.attitude, hover().attitude), 0.03);
  EXPECT_EQ(est.counters().gated, 1u);
}

TEST_F(Gating, ReinitialisesAfterConsecutiveRejections) {
  settle(60);
  ASSERT_EQ(params.reinit_after_rejections, 3);
  test::Truth moved = hover();
  moved.position_m.x() += 0.5;  // picked up and put down elsewhere between two frames
  for (int i = 1; i < params.reinit_after_rejections; ++i) {
    EXPECT_EQ(feed(mocap.pose(moved, frame++)).validity, graph::StateValidity::kPredicting);
  }
  EXPECT_EQ(est.counters().gated, 2u);
  const auto s = feed(mocap.pose(moved, frame++));
  EXPECT_EQ(s.validity, graph::StateValidity::kValid);
  EXPECT_LT((s.position_m - moved.position_m).norm(), 0.002);
  EXPECT_EQ(s.velocity_mps, Eigen::Vector3d::Zero());
  EXPECT_EQ(est.counters().reinitialised, 1u);
  for (int end = frame + 30; frame < end; ++frame) feed(mocap.pose(moved, frame));
  const auto c = est.counters();
  EXPECT_EQ(c.gated, 2u);
  EXPECT_EQ(c.reinitialised, 1u);
  EXPECT_EQ(c.initialised, 1u);
}

TEST_F(Gating, AGoodPoseBetweenRejectionsRestartsTheCount) {
  settle(60);
  for (int i = 0; i < 10; ++i) {
    graph::MocapPose outlier = mocap.pose(hover(), frame++);
    outlier.position_m.y() -= 0.5;
    feed(outlier);
    feed(mocap.pose(hover(), frame++));
  }
  EXPECT_EQ(est.counters().gated, 10u);
  EXPECT_EQ(est.counters().reinitialised, 0u);
}

}  // namespace
}  // namespace pogo::estimator
