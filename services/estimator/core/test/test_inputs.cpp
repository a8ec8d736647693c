// Bad input never crashes or corrupts the estimate: it is rejected and counted.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "estimator_test_support.hpp"

namespace pogo::estimator {
namespace {

using graph::StateValidity;

test::Truth cruising(double t_s) {
  test::Truth tr;
  tr.velocity_mps = {-0.3, 0.2, 0.1};
  tr.position_m = Eigen::Vector3d(1.0, 0.0, 1.0) + t_s * tr.velocity_mps;
  tr.angular_velocity_radps = {0.0, 0.0, 0.5};
  tr.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(0.5 * t_s, Eigen::Vector3d::UnitZ()));
  return tr;
}

bool finite(const graph::VehicleState& s) {
  return s.position_m.allFinite() && s.velocity_mps.allFinite() && s.attitude.coeffs().allFinite() &&
         s.angular_velocity_radps.allFinite();
}

class Inputs : public ::testing::Test {
 protected:
  graph::MocapPose good(int k) { return mocap.pose(cruising(test::frame_s(k)), k); }
  graph::VehicleState feed(const graph::MocapPose& p) {
    ++fed;
    return est.on_pose(p, p.time.stamp_ns);
  }
  void fly(int from, int to) {
    for (int k = from; k <= to; ++k) feed(good(k));
  }
  EstimatorParams params = test::shipped();
  Estimator est{params};
  test::Mocap mocap{params, 21};
  std::uint64_t fed = 0;
};

TEST_F(Inputs, NonFiniteNumbersAreCounted) {
  fly(0, 60);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  graph::MocapPose p = good(61);
  p.position_m.y() = nan;
  EXPECT_EQ(feed(p).validity, StateValidity::kPredicting);
  p = good(62);
  p.attitude.x() = inf;
  feed(p);
  p = good(63);
  p.mean_error_m = nan;
  const auto s = feed(p);
  EXPECT_TRUE(finite(s));
  EXPECT_EQ(est.counters().non_finite, 3u);
  const auto next = feed(good(64));
  EXPECT_EQ(next.validity, StateValidity::kValid);
  EXPECT_LT((next.position_m - cruising(test::frame_s(64)).position_m).norm(), 0.002);
  EXPECT_EQ(est.counters().poses(), fed);
}

TEST_F(Inputs, NonUnitQuaternionsAreCounted) {
  fly(0, 60);
  graph::MocapPose p = good(61);
  p.attitude.coeffs() *= 1.01;
  feed(p);
  p = good(62);
  p.attitude.coeffs().setZero();
  EXPECT_TRUE(finite(feed(p)));
  EXPECT_EQ(est.counters().non_unit, 2u);
  p = good(63);
  p.attitude.coeffs() *= 1.0005;  // within the tolerance: float rounding of a real bridge
  EXPECT_EQ(feed(p).validity, StateValidity::kValid);
  EXPECT_NEAR(est.on_pose(good(64), test::frame_ns(64)).attitude.norm(), 1.0, 1e-12);
  ++fed;
  EXPECT_EQ(est.counters().poses(), fed);
}

TEST_F(Inputs, RepeatedAndOutOfOrderStampsAreIgnored) {
  fly(0, 30);
  const auto before = est.on_pose(good(30), test::frame_ns(30));  // a resent frame
  ++fed;
  EXPECT_EQ(before.validity, StateValidity::kValid);
  const auto old = feed(good(25));
  EXPECT_EQ(old.validity, StateValidity::kValid);
  EXPECT_TRUE(test::same_bits(old, [&] {
    auto s = before;
    s.time.mocap_stamp_ns = test::frame_ns(25);
    s.time.stamp_ns = test::frame_ns(25);
    s.time.mocap_frame = 25;
    return s;
  }())) << "an old pose changes nothing";
  fly(31, 60);
  const auto c = est.counters();
  EXPECT_EQ(c.repeated, 1u);
  EXPECT_EQ(c.out_of_order, 1u);
  EXPECT_EQ(c.clock_resets, 0u);
  EXPECT_EQ(c.gated, 0u);
  EXPECT_EQ(c.poses(), fed);
}

TEST_F(Inputs, IrregularStampsAndDroppedFramesAreFine) {
  model::GaussianSource jitter(9);
  graph::VehicleState s;
  Eigen::Vector3d velocity_bias = Eigen::Vector3d::Zero(), rate_bias = Eigen::Vector3d::Zero();
  int n = 0;
  for (int k = 0; k < 300; ++k) {
    if (k % 7 == 3) continue;  // dropped frames
    const double t_s = test::frame_s(k) + 0.003 * (jitter.uniform01() - 0.5);
    graph::MocapPose p = mocap.pose(cruising(t_s), k);
    p.time.stamp_ns = test::kEpochNs + std::llround(t_s * 1e9);
    s = feed(p);
    if (k >= 240) {
      velocity_bias += s.velocity_mps - cruising(t_s).velocity_mps;
      rate_bias += s.angular_velocity_radps - cruising(t_s).angular_velocity_radps;
      ++n;
    }
  }
  EXPECT_EQ(s.validity, StateValidity::kValid);
  EXPECT_LT(velocity_bias.norm() / n, 0.01);
  EXPECT_LT(rate_bias.norm() / n, 0.1);
  EXPECT_EQ(est.counters().gated, 0u);
  EXPECT_EQ(est.counters().impacts, 0u);
}

TEST_F(Inputs, AClockSteppedBackRestartsAfterAFewPoses) {
  fly(0, 60);
  const graph::StampNs back_ns = 3600LL * 1'000'000'000;  // the host clock stepped back one hour
  graph::VehicleState s;
  for (int k = 61; k <= 90; ++k) {
    graph::MocapPose p = good(k);
    p.time.stamp_ns -= back_ns;
    s = feed(p);
  }
  EXPECT_EQ(s.validity, StateValidity::kValid);
  const auto c = est.counters();
  EXPECT_EQ(c.out_of_order, static_cast<std::uint64_t>(params.reinit_after_rejections - 1));
  EXPECT_EQ(c.clock_resets, 1u);
  EXPECT_EQ(c.initialised, 2u);
  EXPECT_EQ(c.poses(), fed);
}

TEST_F(Inputs, ExtremeStampsNeitherCrashNorLockTheVehicleOut) {
  fly(0, 30);
  for (graph::StampNs t : {std::numeric_limits<graph::StampNs>::max(), graph::StampNs{0},
                           std::numeric_limits<graph::StampNs>::min(), graph::StampNs{-1}}) {
    graph::MocapPose p = good(31);
    p.time.stamp_ns = t;
    EXPECT_TRUE(finite(feed(p)));
    for (const auto& st : est.tick(t)) EXPECT_TRUE(finite(st));
  }
  graph::VehicleState s;
  for (int k = 32; k < 60; ++k) s = feed(good(k));
  EXPECT_EQ(s.validity, StateValidity::kValid);
  EXPECT_LT((s.position_m - cruising(test::frame_s(59)).position_m).norm(), 0.002);
  EXPECT_EQ(est.counters().poses(), fed);
}

TEST_F(Inputs, VehiclesBeyondTheLimitAreRefused) {
  params.max_vehicles = 2;
  Estimator small(params);
  for (const graph::VehicleId id : std::vector<graph::VehicleId>{7, 3, 9, 3}) {
    graph::MocapPose p = good(0);
    p.vehicle_id = id;
    const auto s = small.on_pose(p, p.time.stamp_ns + 5);
    EXPECT_EQ(s.vehicle_id, id);
    EXPECT_EQ(s.time.stamp_ns, p.time.stamp_ns + 5);
    if (id == 9) {
      EXPECT_EQ(s.validity, StateValidity::kInvalid);
    }
  }
  const auto c = small.counters();
  EXPECT_EQ(c.refused, 1u);
  EXPECT_EQ(c.initialised, 2u);
  EXPECT_EQ(c.repeated, 1u);
  EXPECT_EQ(small.counters(9), Counters{});
}

}  // namespace
}  // namespace pogo::estimator
