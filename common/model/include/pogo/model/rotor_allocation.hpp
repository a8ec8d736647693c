#pragma once
// Mapping between per-rotor forces and the body wrench (thrust along b3, then torques).
//
// Planar: rotors at x = -arm, +arm; wrench (f, tau_y-like) with tau = arm (f2 - f1).
// Quad (X, Crazyflie numbering, body x forward, y left): M1 front-right (+d,-d), M2 back-right (-d,-d),
// M3 back-left (-d,+d), M4 front-left (+d,+d), d = arm / sqrt(2). M1 and M3 turn counter-clockwise
// (seen from above), so their drag torque on the body is -z, as in the Crazyflie firmware's power
// distribution: tau = (sum y_i f_i, -sum x_i f_i, kappa (-f1 + f2 - f3 + f4)).

#include <Eigen/Core>
#include <Eigen/LU>

#include "pogo/model/params.hpp"

namespace pogo::model {

template <int N>
class RotorAllocation {
 public:
  using Forces = Eigen::Matrix<double, N, 1>;
  using Wrench = Eigen::Matrix<double, N, 1>;
  using Matrix = Eigen::Matrix<double, N, N>;

  RotorAllocation(const Matrix& wrench_from_forces, double force_max_n)
      : mix_(wrench_from_forces), unmix_(wrench_from_forces.inverse()), max_(force_max_n) {}

  Wrench wrench(const Forces& f) const { return mix_ * f; }
  const Matrix& mixing() const { return mix_; }
  /// The exact inverse, ignoring limits (the rotors may then need negative force).
  Forces unlimited(const Wrench& w) const { return unmix_ * w; }
  /// The exact inverse with each rotor clamped to [0, max] independently (the authors' simulator).
  Forces clip(const Wrench& w) const { return unlimited(w).cwiseMax(0.0).cwiseMin(max_); }
  /// Keeps the torques when the rotors saturate: torques are scaled down only if their spread alone
  /// exceeds the rotor range, and the thrust gives way first. This is what flight stacks do so that
  /// attitude stays controllable at zero or full throttle.
  Forces attitude_priority(const Wrench& w) const;

  double force_max_n() const { return max_; }

 private:
  Matrix mix_;
  Matrix unmix_;
  double max_;
};

RotorAllocation<2> planar_allocation(const PlanarParams& p);
RotorAllocation<4> quad_allocation(const QuadParams& p);

template <int N>
typename RotorAllocation<N>::Forces RotorAllocation<N>::attitude_priority(const Wrench& w) const {
  Wrench torque_only = w;
  torque_only[0] = 0.0;
  Forces from_torque = unmix_ * torque_only;
  const Forces per_thrust = unmix_.col(0);
  const double spread = from_torque.maxCoeff() - from_torque.minCoeff();
  if (spread > max_) from_torque *= max_ / spread;
  double lo = 0.0;
  double hi = 1e300;
  for (int i = 0; i < N; ++i) {
    lo = std::max(lo, -from_torque[i] / per_thrust[i]);
    hi = std::min(hi, (max_ - from_torque[i]) / per_thrust[i]);
  }
  const double thrust = std::min(std::max(w[0], lo), hi);
  return (thrust * per_thrust + from_torque).cwiseMax(0.0).cwiseMin(max_);
}

}  // namespace pogo::model
