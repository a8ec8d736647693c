#pragma once
// Shared by the estimator tests: the shipped parameters, 60 Hz mocap stamps and noisy poses of a truth.

#include <cmath>
#include <cstring>

#include "pogo/config/param_file.hpp"
#include "pogo/estimator/estimator.hpp"
#include "pogo/estimator/kinematics.hpp"
#include "pogo/model/rotor_noise.hpp"

namespace pogo::estimator::test {

inline EstimatorParams shipped() {
  const auto file = config::ParamFile::load(POGO_ESTIMATOR_YAML);
  auto root = file.root();
  EstimatorParams p = load_estimator_params(root.section("estimator"));
  root.finish();
  return p;
}

/// A wall-clock-sized epoch, so that the tests exercise stamps as large as the graph's.
constexpr graph::StampNs kEpochNs = 1'700'000'000'000'000'000;

/// Frame k of a 60 Hz mocap (not a whole number of nanoseconds apart: rounded, as a real bridge's are).
inline graph::StampNs frame_ns(int k) { return kEpochNs + std::llround(k * 1e9 / 60.0); }
inline double frame_s(int k) { return k / 60.0; }

struct Truth {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();
  Eigen::Vector3d angular_velocity_radps = Eigen::Vector3d::Zero();
};

/// The shipped mocap noise model: Gaussian position and small-angle attitude errors.
class Mocap {
 public:
  Mocap(double position_sigma_m, double attitude_sigma_rad, std::uint64_t seed)
      : position_sigma_m_(position_sigma_m), attitude_sigma_rad_(attitude_sigma_rad), rng_(seed) {}
  explicit Mocap(const EstimatorParams& p, std::uint64_t seed = 1) : Mocap(p.position_sigma_m, p.attitude_sigma_rad, seed) {}

  graph::MocapPose pose(const Truth& truth, int frame, graph::VehicleId id = 1) {
    graph::MocapPose p;
    p.vehicle_id = id;
    p.time = graph::Provenance{frame_ns(frame), frame_ns(frame), static_cast<std::uint32_t>(frame)};
    p.position_m = truth.position_m + position_sigma_m_ * normal3();
    p.attitude = truth.attitude * exp_quaternion(attitude_sigma_rad_ * normal3());
    p.mean_error_m = position_sigma_m_;
    p.tracking_valid = true;
    return p;
  }

 private:
  Eigen::Vector3d normal3() {
    const double x = rng_.standard_normal();
    const double y = rng_.standard_normal();
    return {x, y, rng_.standard_normal()};
  }
  double position_sigma_m_;
  double attitude_sigma_rad_;
  model::GaussianSource rng_;
};

inline double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return log_quaternion(a.conjugate() * b).norm();
}

/// Every bit of a state, for determinism checks (the padding of State is never written through it).
inline bool same_bits(const graph::VehicleState& a, const graph::VehicleState& b) {
  const auto eq = [](const auto& x, const auto& y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  return a.vehicle_id == b.vehicle_id && eq(a.time.stamp_ns, b.time.stamp_ns) &&
         eq(a.time.mocap_stamp_ns, b.time.mocap_stamp_ns) && a.time.mocap_frame == b.time.mocap_frame &&
         eq(a.position_m, b.position_m) && eq(a.velocity_mps, b.velocity_mps) &&
         eq(a.attitude.coeffs(), b.attitude.coeffs()) && eq(a.angular_velocity_radps, b.angular_velocity_radps) &&
         a.validity == b.validity;
}

}  // namespace pogo::estimator::test
