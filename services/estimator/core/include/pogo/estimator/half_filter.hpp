#pragma once
// One half of the vehicle filter (translation or rotation, see kinematics.hpp): an error-state Kalman
// filter over a value and its derivatives that measures the value.
//
// A pose is tried under two hypotheses: flight noise first and, if its normalized innovation squared
// (NIS) fails the gate, flight noise plus one impact (a jump of the first derivative, see ProcessNoise).
// A bounce thus passes the gate and, because the impact hypothesis makes the rate uncertain, is
// followed within a pose or two instead of being smoothed away; a pose that fails both is the
// caller's to reject.

#include "pogo/estimator/kinematics.hpp"

namespace pogo::estimator {

template <class Kinematics>
class HalfFilter {
 public:
  using Mean = typename Kinematics::Mean;
  using Measurement = typename Kinematics::Measurement;
  using Covariance = typename Kinematics::Jacobian;
  /// One sigma per derivative, for start().
  using DerivativeSigmas = Eigen::Matrix<double, Kinematics::kOrder - 1, 1>;

  /// The result of fusing one measurement, not yet committed.
  struct Candidate {
    Mean mean;
    Covariance covariance;
    double nis = 0.0;
    bool impact = false;  ///< the impact hypothesis was needed (and, if nis > gate, failed too)
  };

  /// `measurement_sigma` in the value's unit; `impact_sigma` is the jump of the first derivative the
  /// impact hypothesis adds to the flight noise (0: no impact hypothesis). Validated by the caller.
  HalfFilter(double measurement_sigma, double flight_density, double impact_sigma);

  /// Starts at the measured value with zero derivatives of the given uncertainties.
  void start(const Measurement& z, const DerivativeSigmas& sigmas);

  /// The update by z after dt_s (> 0) under the first hypothesis whose NIS is within gate_nis (the
  /// impact one only if `impact_possible`); if none is, nis > gate_nis.
  Candidate fuse(double dt_s, const Measurement& z, double gate_nis, bool impact_possible) const;
  void commit(const Candidate& c);

  Mean predicted(double dt_s) const { return Kinematics::propagate(mean_, dt_s); }
  const Mean& mean() const { return mean_; }

 private:
  Candidate update(double dt_s, const Measurement& z, const ProcessNoise& noise) const;

  Eigen::Matrix3d measurement_covariance_;
  ProcessNoise flight_;
  ProcessNoise impact_;
  Mean mean_;
  Covariance covariance_ = Covariance::Identity();
};

extern template class HalfFilter<LinearKinematics>;
extern template class HalfFilter<RotationalKinematics>;

using TranslationFilter = HalfFilter<LinearKinematics>;
using AttitudeFilter = HalfFilter<RotationalKinematics>;

}  // namespace pogo::estimator
