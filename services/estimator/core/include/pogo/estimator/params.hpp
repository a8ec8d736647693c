#pragma once
// Tuning of the state estimator. SI units, the unit in every name; deploy/estimator.yaml explains the
// shipped values. validate() throws std::invalid_argument naming the field by its YAML key, so an
// Estimator can never be built from an inconsistent set.

#include "pogo/config/param_file.hpp"

namespace pogo::estimator {

struct EstimatorParams {
  // Mocap noise (one sigma per axis).
  double position_sigma_m = 0.0005;
  double attitude_sigma_rad = 0.005;  ///< small-angle error of the measured attitude

  // Flight: spectral densities of the white noise on the jerk (the translation keeps an acceleration,
  // see kinematics.hpp) and on the angular acceleration.
  double jerk_density_m2ps5 = 100.0;
  double angular_accel_density_rad2ps3 = 10.0;

  // Impact: the second hypothesis tried when a pose fails the gate under the flight noise. A bounce is
  // modelled as one velocity (rate) jump of this sigma at an unknown instant between two poses;
  // 0 turns the hypothesis off. It is tried only for poses below impact_max_height_m (the pogo meets
  // the ground at z = 0), so that higher up a glitch of a few centimetres is gated, not taken for a bounce.
  double impact_velocity_sigma_mps = 3.0;
  double impact_rate_sigma_radps = 6.0;
  double impact_max_height_m = 0.15;

  // The velocity and rate are unknown when the filter (re)starts from one pose.
  double initial_velocity_sigma_mps = 2.0;
  double initial_accel_sigma_mps2 = 10.0;
  double initial_rate_sigma_radps = 10.0;

  /// Chi-square threshold on the normalized innovation squared, 3 degrees of freedom, applied to the
  /// position and to the attitude innovation separately.
  double gate_nis = 16.27;
  /// This many consecutive gated poses (or out-of-order stamps) re-initialise from the last one.
  int reinit_after_rejections = 3;

  /// Without a fused pose the state is predicted for this long (kPredicting), then kInvalid.
  double predict_for_s = 0.1;
  /// tick() reports a vehicle whose last pose is older than this.
  double pose_timeout_s = 0.05;

  /// A pose quaternion whose norm is further than this from 1 is rejected; closer ones are normalized.
  double quaternion_norm_tolerance = 1e-3;
  /// Vehicles beyond this many distinct ids are refused, so stray ids cannot grow memory without bound. Not read from
  /// the file: pogo-estimator sets it to the instances its state writer holds (deploy/dds/profiles.xml), the bound
  /// every service of the graph checks its fleet against, so no vehicle the graph flies is ever cut off here.
  int max_vehicles = 256;

  void validate() const;
  bool operator==(const EstimatorParams&) const = default;
};

/// Reads every key of EstimatorParams from `section` (missing, unknown or out-of-range keys are
/// pogo::config::ParamError naming the file and the key) and calls finish() on it.
EstimatorParams load_estimator_params(config::Section section);

}  // namespace pogo::estimator
