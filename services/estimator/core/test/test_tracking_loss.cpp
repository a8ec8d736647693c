// Tracking loss: kPredicting for predict_for_s after the last fused pose, then kInvalid, whether the
// poses stop (tick) or keep coming with tracking_valid = false.
#include <gtest/gtest.h>

#include "estimator_test_support.hpp"

namespace pogo::estimator {
namespace {

using graph::StateValidity;

test::Truth cruising(double t_s) {
  test::Truth tr;
  tr.velocity_mps = {0.4, 0.0, -0.2};
  tr.position_m = Eigen::Vector3d(0.0, 0.0, 1.0) + t_s * tr.velocity_mps;
  return tr;
}

constexpr graph::StampNs kMs = 1'000'000;

class TrackingLoss : public ::testing::Test {
 protected:
  /// Frames [0, last] of two vehicles, 1 and 2; returns the last one's stamp.
  graph::StampNs fly_until(int last) {
    for (int k = 0; k <= last; ++k) {
      est.on_pose(mocap.pose(cruising(test::frame_s(k)), k, 1), test::frame_ns(k));
      est.on_pose(mocap.pose(cruising(test::frame_s(k)), k, 2), test::frame_ns(k));
    }
    return test::frame_ns(last);
  }
  EstimatorParams params = test::shipped();
  Estimator est{params};
  test::Mocap mocap{params, 5};
};

TEST_F(TrackingLoss, TickPredictsThenInvalidatesAtTheConfiguredTimes) {
  ASSERT_EQ(params.pose_timeout_s, 0.05);
  ASSERT_EQ(params.predict_for_s, 0.1);
  const graph::StampNs last = fly_until(119);
  // Vehicle 2 keeps coming; vehicle 1 is gone.
  const auto keep_2 = [&](int k) { est.on_pose(mocap.pose(cruising(test::frame_s(k)), k, 2), test::frame_ns(k)); };
  EXPECT_TRUE(est.tick(last + 50 * kMs).empty()) << "within pose_timeout_s";
  keep_2(120);
  keep_2(121);
  keep_2(122);
  keep_2(123);

  const graph::StampNs now = last + 60 * kMs;
  const auto states = est.tick(now);
  ASSERT_EQ(states.size(), 1u);
  const auto& s = states[0];
  EXPECT_EQ(s.vehicle_id, 1);
  EXPECT_EQ(s.validity, StateValidity::kPredicting);
  EXPECT_EQ(s.time.stamp_ns, now);
  EXPECT_EQ(s.time.mocap_stamp_ns, last) << "derives from the last fused pose";
  EXPECT_EQ(s.time.mocap_frame, 119u);
  EXPECT_LT((s.position_m - cruising(test::frame_s(119) + 0.06).position_m).norm(), 0.01) << "predicted, not held";
  EXPECT_LT((s.velocity_mps - cruising(0.0).velocity_mps).norm(), 0.2);

  keep_2(124);
  keep_2(125);
  keep_2(126);
  EXPECT_EQ(est.tick(last + 100 * kMs).at(0).validity, StateValidity::kPredicting) << "exactly predict_for_s";
  const auto late = est.tick(last + 100 * kMs + 1).at(0);
  EXPECT_EQ(late.validity, StateValidity::kInvalid);
  EXPECT_EQ(late.velocity_mps, Eigen::Vector3d::Zero());
  EXPECT_EQ(late.angular_velocity_radps, Eigen::Vector3d::Zero());
  EXPECT_EQ(est.tick(last + 3600'000 * kMs).at(0).validity, StateValidity::kInvalid) << "an hour later";

  // It comes back: a fresh start, not a prediction across the gap.
  const int back = 200;
  const auto s_back = est.on_pose(mocap.pose(cruising(test::frame_s(back)), back, 1), test::frame_ns(back));
  EXPECT_EQ(s_back.validity, StateValidity::kValid);
  EXPECT_EQ(est.counters(1).initialised, 2u);
  for (const auto& st : est.tick(test::frame_ns(back) + 10 * kMs)) EXPECT_NE(st.vehicle_id, 1);
}

TEST_F(TrackingLoss, InvalidTrackingFlagPredictsThenInvalidates) {
  fly_until(59);
  for (int k = 60; k <= 70; ++k) {
    graph::MocapPose p = mocap.pose(cruising(test::frame_s(k)), k, 1);
    p.tracking_valid = false;
    p.position_m = Eigen::Vector3d::Constant(std::nan(""));  // stale or garbage: must not be looked at
    const graph::StampNs now = test::frame_ns(k) + 2 * kMs;
    const auto s = est.on_pose(p, now);
    EXPECT_EQ(s.time.stamp_ns, now);
    EXPECT_EQ(s.time.mocap_frame, static_cast<std::uint32_t>(k));
    // Frame 65 is exactly 0.1 s after frame 59.
    EXPECT_EQ(s.validity, k <= 65 ? StateValidity::kPredicting : StateValidity::kInvalid) << "frame " << k;
    if (k <= 65) {
      EXPECT_LT((s.position_m - cruising(test::frame_s(k)).position_m).norm(), 0.015);
    }
    EXPECT_TRUE(s.position_m.allFinite());
  }
  for (const auto& st : est.tick(test::frame_ns(70) + 10 * kMs)) {
    EXPECT_NE(st.vehicle_id, 1) << "poses still come: not a silent vehicle";
  }
  EXPECT_EQ(est.counters(1).tracking_lost, 11u);
  const auto s = est.on_pose(mocap.pose(cruising(test::frame_s(71)), 71, 1), test::frame_ns(71));
  EXPECT_EQ(s.validity, StateValidity::kValid);
  EXPECT_EQ(est.counters(1).initialised, 2u);
}

TEST_F(TrackingLoss, ShortDropoutBridgesWithoutRestart) {
  fly_until(59);
  const auto s = est.on_pose(mocap.pose(cruising(test::frame_s(64)), 64, 1), test::frame_ns(64));
  EXPECT_EQ(s.validity, StateValidity::kValid);
  EXPECT_EQ(est.counters(1).initialised, 1u);
  EXPECT_EQ(est.counters(1).gated, 0u);
  EXPECT_LT((s.velocity_mps - cruising(0.0).velocity_mps).norm(), 0.1);
}

TEST(TrackingLossEdge, AVehicleNeverTrackedIsInvalid) {
  Estimator est(test::shipped());
  graph::MocapPose p;
  p.vehicle_id = 4;
  p.time.stamp_ns = test::frame_ns(0);
  p.tracking_valid = false;
  EXPECT_EQ(est.on_pose(p, p.time.stamp_ns).validity, StateValidity::kInvalid);
  const auto states = est.tick(p.time.stamp_ns + 1'000'000'000);
  ASSERT_EQ(states.size(), 1u);
  EXPECT_EQ(states[0].validity, StateValidity::kInvalid);
  EXPECT_EQ(states[0].vehicle_id, 4);
}

}  // namespace
}  // namespace pogo::estimator

namespace pogo::estimator {
namespace {

TEST(FrozenStream, IdenticalPosesAreLostTrackingNotAVehicleAtRest) {
  Estimator est(test::shipped());
  test::Mocap mocap(test::shipped(), 3);
  test::Truth still;
  still.position_m = {0.0, 0.0, 0.3};
  graph::MocapPose last;
  for (int k = 0; k < 60; ++k) {
    last = mocap.pose(still, k);
    ASSERT_EQ(est.on_pose(last, test::frame_ns(k)).validity, graph::StateValidity::kValid);
  }
  // The stream stalls: the same pose, bit for bit, with fresh stamps.
  graph::StateValidity v = graph::StateValidity::kValid;
  int k = 60;
  for (; k < 120 && v != graph::StateValidity::kInvalid; ++k) {
    graph::MocapPose frozen = last;
    frozen.time = graph::Provenance{test::frame_ns(k), test::frame_ns(k), static_cast<std::uint32_t>(k)};
    v = est.on_pose(frozen, test::frame_ns(k)).validity;
  }
  EXPECT_EQ(v, graph::StateValidity::kInvalid);
  EXPECT_LE(test::frame_s(k) - test::frame_s(60), test::shipped().predict_for_s + 2.0 / 60.0);
  EXPECT_GT(est.counters().frozen, 0u);
}

}  // namespace
}  // namespace pogo::estimator
