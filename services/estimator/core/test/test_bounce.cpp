// Tracking real bounces: the project's 3-D plant with the shipped Crazyflie + pogo parameters, dropped
// from 0.3 m with the rotors off and seen at 60 Hz. The spring's ~300 m/s^2 for ~20 ms falls between
// two poses or inside one; the ground-direction noise kicks the rates at each touchdown.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "pogo/model/quad_plant.hpp"
#include "pogo/sim/study_params.hpp"
#include "estimator_test_support.hpp"

namespace pogo::estimator {
namespace {

struct Frame {
  test::Truth truth;
  bool contact = false;
};

/// One drop, sampled at 60 Hz until the vehicle tips over and crashes (a few bounces, rotors off).
std::vector<Frame> drop(std::uint64_t seed) {
  constexpr int kStepsPerFrame = 20;
  constexpr double kStepS = 1.0 / (60.0 * kStepsPerFrame);
  auto study = sim::load_quad_study(config::ParamFile::load(sim::params_dir() / "crazyflie21_pogo.yaml"));
  // A noise draw every step, as the drops these bounds were set on had: the rotors are off, but the draws share
  // the generator with the touchdowns' ground angles, so holding them over 1 ms would give other drops.
  study.vehicle.noise.rotor_interval_s = kStepS;
  model::QuadPlant plant(study.vehicle, model::Integrator::kRk4, seed);
  model::RigidState start;
  start.position_m = {0.2, -0.1, 0.3};
  plant.reset(start);
  std::vector<Frame> frames;
  for (int k = 0; k < 120 && !plant.crashed(); ++k) {
    const auto s = plant.state();
    frames.push_back({{s.position_m, s.velocity_mps, s.attitude, s.angular_velocity_radps}, plant.contact().in_contact});
    for (int i = 0; i < kStepsPerFrame; ++i) plant.step(Eigen::Vector4d::Zero(), kStepS);
  }
  return frames;
}

struct BounceStats {
  Counters counters;
  int contact_frames = 0;
  double velocity_before_mps = 0.0;  ///< worst error in the first fall, once converged (0.1 s)
  double velocity_first_mps = 0.0;   ///< worst error at the first pose after a contact
  double velocity_later_mps = 0.0;   ///< worst error from the second pose after a contact on
  double rate_later_radps = 0.0;     ///< worst rate error from the fourth pose after a contact on
};

/// Eight drops (plant seeds 1-8) through fresh estimators; errors are the worst over all flight poses.
BounceStats track_drops(const EstimatorParams& params) {
  BounceStats out;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const auto frames = drop(seed);
    Estimator est(params);
    test::Mocap mocap(params, seed + 100);
    int since_contact = -1;  // flight poses since the last contact pose; -1 before the first
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const int frame = static_cast<int>(k);
      const auto& f = frames[k];
      const auto s = est.on_pose(mocap.pose(f.truth, frame), test::frame_ns(frame));
      if (f.contact) {
        ++out.contact_frames;
        since_contact = 0;
        continue;
      }
      const double v = (s.velocity_mps - f.truth.velocity_mps).norm();
      const double w = (s.angular_velocity_radps - f.truth.angular_velocity_radps).norm();
      if (since_contact < 0) {
        if (frame >= 6) out.velocity_before_mps = std::max(out.velocity_before_mps, v);
        continue;
      }
      ++since_contact;
      double& worst = since_contact == 1 ? out.velocity_first_mps : out.velocity_later_mps;
      worst = std::max(worst, v);
      if (since_contact >= 4) out.rate_later_radps = std::max(out.rate_later_radps, w);
    }
    out.counters += est.counters();
  }
  return out;
}

void print(const char* what, const BounceStats& b) {
  std::printf(
      "%s: %lu poses (%d in contact): %lu fused, %lu impacts, %lu gated, %lu re-initialised; velocity error "
      "%.3f m/s in the first fall, %.3f at the first pose after contact, %.3f later; rate error %.2f rad/s\n",
      what, b.counters.poses(), b.contact_frames, b.counters.fused, b.counters.impacts, b.counters.gated,
      b.counters.reinitialised, b.velocity_before_mps, b.velocity_first_mps, b.velocity_later_mps, b.rate_later_radps);
}

TEST(Bounce, TrackedAt60HzWithoutRejections) {
  const BounceStats b = track_drops(test::shipped());
  print("shipped", b);
  ASSERT_GT(b.contact_frames, 10);
  EXPECT_EQ(b.counters.gated, 0u);
  EXPECT_EQ(b.counters.reinitialised, 0u);
  EXPECT_GT(b.counters.impacts, 0u);
  EXPECT_LT(b.velocity_before_mps, 0.12) << "the free fall is followed without lag";
  EXPECT_LT(b.velocity_first_mps, 0.6);
  EXPECT_LT(b.velocity_later_mps, 0.15);
  EXPECT_LT(b.rate_later_radps, 1.0);
}

TEST(Bounce, FlightNoiseAloneWouldGateIt) {
  EstimatorParams params = test::shipped();
  params.impact_velocity_sigma_mps = 0.0;
  params.impact_rate_sigma_radps = 0.0;
  const BounceStats b = track_drops(params);
  print("without the impact hypothesis", b);
  EXPECT_GT(b.counters.gated, 10u);
  EXPECT_GT(b.counters.reinitialised, 5u);
  EXPECT_GT(b.velocity_first_mps, 2.0);
}

}  // namespace
}  // namespace pogo::estimator
