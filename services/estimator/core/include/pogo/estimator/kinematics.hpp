#pragma once
// The two halves of the vehicle filter share one error-state Kalman filter (half_filter.hpp) over a
// value and its derivatives, measuring the value; these policies say what the value is.
//   Linear:     position, velocity, acceleration (world), additive error; white jerk drives it.
//   Rotational: attitude (body to world) and angular velocity (body); white angular acceleration
//               drives it; the attitude error δθ is on the right, q_true = q ⊗ Exp(δθ), so it lives
//               in the body frame of the rate.
// Why the translation keeps an acceleration: a pogo spends most of a hop ballistic, a constant -g for
// a quarter of a second, which a constant-velocity model follows only with a lag (or, tuned to follow
// it, without smoothing anything); a constant-acceleration model follows it exactly.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace pogo::estimator {

/// A value of 3 components and its first Order - 1 derivatives.
template <int Order>
using StateVector = Eigen::Matrix<double, 3 * Order, 1>;
template <int Order>
using StateMatrix = Eigen::Matrix<double, 3 * Order, 3 * Order>;

/// What moves the state between two measurements.
struct ProcessNoise {
  double density = 0.0;        ///< white noise on the highest derivative [unit^2 / s^(2 Order - 1)]
  double impulse_sigma = 0.0;  ///< one jump of the first derivative at an unknown instant [unit/s]
};

/// Covariance the noise adds over dt_s: the integrated white noise plus, for the impulse, a jump at an
/// instant uniformly distributed in the interval (value error (dt - t) jump, first derivative jump).
template <int Order>
StateMatrix<Order> process_covariance(double dt_s, const ProcessNoise& noise);

Eigen::Quaterniond exp_quaternion(const Eigen::Vector3d& rotation_vector_rad);
/// The rotation vector of q or of -q, whichever is the shorter rotation: the sign of q is meaningless.
Eigen::Vector3d log_quaternion(const Eigen::Quaterniond& q);
/// The right Jacobian of SO(3): how a rate error moves the attitude error over one step.
Eigen::Matrix3d right_jacobian(const Eigen::Vector3d& rotation_vector_rad);
/// q or -q, chosen by the coefficients alone, so both signs of one rotation give identical numbers.
Eigen::Quaterniond canonical(const Eigen::Quaterniond& q);

struct LinearKinematics {
  static constexpr int kOrder = 3;
  struct Mean {
    Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
    Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
    Eigen::Vector3d acceleration_mps2 = Eigen::Vector3d::Zero();
  };
  using Measurement = Eigen::Vector3d;
  using Error = StateVector<kOrder>;
  using Jacobian = StateMatrix<kOrder>;

  static Mean start(const Measurement& z) { return {z, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}; }
  static Mean propagate(const Mean& m, double dt_s);
  static Jacobian transition(const Mean& m, double dt_s);
  static Eigen::Vector3d residual(const Mean& m, const Measurement& z) { return z - m.position_m; }
  static Mean inject(const Mean& m, const Error& dx);
  static Jacobian reset_jacobian(const Error&) { return Jacobian::Identity(); }
};

struct RotationalKinematics {
  static constexpr int kOrder = 2;
  struct Mean {
    Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();
    Eigen::Vector3d rate_radps = Eigen::Vector3d::Zero();
  };
  using Measurement = Eigen::Quaterniond;
  using Error = StateVector<kOrder>;
  using Jacobian = StateMatrix<kOrder>;

  static Mean start(const Measurement& z) { return {canonical(z), Eigen::Vector3d::Zero()}; }
  static Mean propagate(const Mean& m, double dt_s);
  static Jacobian transition(const Mean& m, double dt_s);
  static Eigen::Vector3d residual(const Mean& m, const Measurement& z);
  static Mean inject(const Mean& m, const Error& dx);
  /// Re-expresses the covariance about the corrected attitude (the "reset" step of a multiplicative filter).
  static Jacobian reset_jacobian(const Error& dx);
};

}  // namespace pogo::estimator
