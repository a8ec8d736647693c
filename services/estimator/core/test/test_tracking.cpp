// Convergence, noise reduction, determinism and the sign of the quaternion.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "estimator_test_support.hpp"

namespace pogo::estimator {
namespace {

using Trajectory = test::Truth (*)(double t_s);

test::Truth constant_velocity(double t_s) {
  test::Truth tr;
  tr.velocity_mps = {0.5, -0.3, 0.2};
  tr.position_m = Eigen::Vector3d(-1.0, 0.5, 0.8) + t_s * tr.velocity_mps;
  tr.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(-2.0, Eigen::Vector3d::UnitZ()));
  return tr;
}

/// A constant body rate: the attitude is q0 Exp(w t).
test::Truth spinning(double t_s) {
  test::Truth tr;
  tr.position_m = {0.0, 0.0, 1.0};
  tr.angular_velocity_radps = {0.3, -0.5, 2.0};
  const Eigen::Quaterniond q0(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1.0, 2.0, 0.0).normalized()));
  tr.attitude = q0 * exp_quaternion(t_s * tr.angular_velocity_radps);
  return tr;
}

/// A hover-like manoeuvre: a 0.5 m circle at 1 rad/s with a vertical wobble, yawing at 1 rad/s.
test::Truth circling(double t) {
  test::Truth tr;
  tr.position_m = {0.5 * std::cos(t), 0.5 * std::sin(t), 1.0 + 0.1 * std::sin(2.0 * t)};
  tr.velocity_mps = {-0.5 * std::sin(t), 0.5 * std::cos(t), 0.2 * std::cos(2.0 * t)};
  tr.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(t, Eigen::Vector3d::UnitZ()));
  tr.angular_velocity_radps = {0.0, 0.0, 1.0};
  return tr;
}

std::vector<graph::VehicleState> run(const EstimatorParams& params, Trajectory truth, int frames, bool flip_signs = false) {
  Estimator est(params);
  test::Mocap mocap(params, 2);
  model::GaussianSource coin(4);
  std::vector<graph::VehicleState> out;
  for (int k = 0; k < frames; ++k) {
    graph::MocapPose p = mocap.pose(truth(test::frame_s(k)), k);
    if (flip_signs && coin.uniform01() < 0.5) p.attitude.coeffs() = -p.attitude.coeffs();
    out.push_back(est.on_pose(p, p.time.stamp_ns + 1'000'000));
  }
  return out;
}

/// The mean over the last `window` states of (estimate - truth) for velocity and rate: the noise
/// averages out, a bias would not.
struct Bias {
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d rate_radps = Eigen::Vector3d::Zero();
};
Bias bias(const std::vector<graph::VehicleState>& states, Trajectory truth, int window) {
  Bias b;
  for (int k = static_cast<int>(states.size()) - window; k < static_cast<int>(states.size()); ++k) {
    const test::Truth tr = truth(test::frame_s(k));
    b.velocity_mps += (states[static_cast<std::size_t>(k)].velocity_mps - tr.velocity_mps) / window;
    b.rate_radps += (states[static_cast<std::size_t>(k)].angular_velocity_radps - tr.angular_velocity_radps) / window;
  }
  return b;
}

TEST(Tracking, ConvergesOnConstantVelocity) {
  const auto states = run(test::shipped(), constant_velocity, 120);
  const test::Truth end = constant_velocity(test::frame_s(119));
  const auto& s = states.back();
  EXPECT_EQ(s.validity, graph::StateValidity::kValid);
  EXPECT_LT((s.position_m - end.position_m).norm(), 0.001);
  EXPECT_LT((s.velocity_mps - end.velocity_mps).norm(), 0.1);
  EXPECT_LT(test::angle_between(s.attitude, end.attitude), 0.005);
  const Bias b = bias(states, constant_velocity, 30);
  EXPECT_LT(b.velocity_mps.norm(), 0.01);
  EXPECT_LT(b.rate_radps.norm(), 0.1);
}

TEST(Tracking, ConvergesOnRotation) {
  const auto states = run(test::shipped(), spinning, 120);
  const test::Truth end = spinning(test::frame_s(119));
  const auto& s = states.back();
  EXPECT_LT(test::angle_between(s.attitude, end.attitude), 0.005);
  EXPECT_LT((s.angular_velocity_radps - end.angular_velocity_radps).norm(), 0.6);
  const Bias b = bias(states, spinning, 30);
  EXPECT_LT(b.rate_radps.norm(), 0.1);
  EXPECT_LT(b.velocity_mps.norm(), 0.01);
}

TEST(Tracking, ReducesNoiseAgainstRawDifferentiation) {
  const EstimatorParams params = test::shipped();
  Estimator est(params);
  test::Mocap mocap(params, 8);
  double filter_v = 0.0, raw_v = 0.0, filter_w = 0.0, raw_w = 0.0;
  int n = 0;
  graph::MocapPose prev;
  for (int k = 0; k < 600; ++k) {
    const test::Truth tr = circling(test::frame_s(k));
    const graph::MocapPose p = mocap.pose(tr, k);
    const auto s = est.on_pose(p, p.time.stamp_ns);
    if (k >= 60) {  // after a second of convergence
      const Eigen::Vector3d raw = (p.position_m - prev.position_m) * 60.0;
      const Eigen::Vector3d raw_rate = log_quaternion(prev.attitude.conjugate() * p.attitude) * 60.0;
      filter_v += (s.velocity_mps - tr.velocity_mps).squaredNorm();
      raw_v += (raw - tr.velocity_mps).squaredNorm();
      filter_w += (s.angular_velocity_radps - tr.angular_velocity_radps).squaredNorm();
      raw_w += (raw_rate - tr.angular_velocity_radps).squaredNorm();
      ++n;
    }
    prev = p;
  }
  const double v_rms = std::sqrt(filter_v / n), v_raw = std::sqrt(raw_v / n);
  const double w_rms = std::sqrt(filter_w / n), w_raw = std::sqrt(raw_w / n);
  RecordProperty("velocity_rms_mps", std::to_string(v_rms) + " vs raw " + std::to_string(v_raw));
  RecordProperty("rate_rms_radps", std::to_string(w_rms) + " vs raw " + std::to_string(w_raw));
  std::printf("velocity RMS %.4f m/s (raw %.4f), rate RMS %.3f rad/s (raw %.3f)\n", v_rms, v_raw, w_rms, w_raw);
  EXPECT_LT(v_rms, 0.7 * v_raw);
  EXPECT_LT(w_rms, 0.6 * w_raw);
  EXPECT_EQ(est.counters().gated, 0u);
  EXPECT_EQ(est.counters().impacts, 0u) << "1 m up: never taken for a bounce";
}

/// A recorded run's worth of events: poses with outliers, a bad value, a dropout and watchdog ticks.
std::vector<graph::VehicleState> replay(const EstimatorParams& params, bool with_ticks) {
  Estimator est(params);
  test::Mocap mocap(params, 6);
  std::vector<graph::VehicleState> out;
  for (int k = 0; k < 400; ++k) {
    if (k >= 200 && k < 215) {
      if (with_ticks) est.tick(test::frame_ns(k));
      continue;  // the vehicle out of view
    }
    graph::MocapPose p = mocap.pose(circling(test::frame_s(k)), k);
    if (k % 50 == 17) p.position_m.z() += 0.5;
    if (k == 99) p.attitude.w() = std::nan("");
    out.push_back(est.on_pose(p, p.time.stamp_ns + 700'000));
    if (with_ticks) {
      for (const auto& s : est.tick(p.time.stamp_ns + 9'000'000)) out.push_back(s);
    }
  }
  return out;
}

TEST(Tracking, SameInputsGiveBitIdenticalOutputs) {
  const EstimatorParams params = test::shipped();
  const auto a = replay(params, true);
  const auto b = replay(params, true);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_TRUE(test::same_bits(a[i], b[i])) << "state " << i;
}

TEST(Tracking, TicksDoNotChangeTheEstimate) {
  const EstimatorParams params = test::shipped();
  auto ticked = replay(params, true);
  const auto plain = replay(params, false);
  std::erase_if(ticked, [](const graph::VehicleState& s) { return s.time.stamp_ns != s.time.mocap_stamp_ns + 700'000; });
  ASSERT_EQ(ticked.size(), plain.size());
  for (std::size_t i = 0; i < plain.size(); ++i) ASSERT_TRUE(test::same_bits(ticked[i], plain[i])) << "state " << i;
}

TEST(Tracking, QuaternionSignDoesNotMatter) {
  const EstimatorParams params = test::shipped();
  const auto plain = run(params, spinning, 240);
  const auto flipped = run(params, spinning, 240, true);
  for (std::size_t i = 0; i < plain.size(); ++i) {
    ASSERT_TRUE(test::same_bits(plain[i], flipped[i])) << "state " << i;
  }
}

}  // namespace
}  // namespace pogo::estimator
