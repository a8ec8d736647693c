#include "pogo/estimator/kinematics.hpp"

#include <cmath>

namespace pogo::estimator {
namespace {

// Below this angle the series forms are exact to double precision and the closed forms divide by ~0.
constexpr double kSmallAngleRad = 1e-6;

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

double factorial(int n) { return n <= 1 ? 1.0 : n * factorial(n - 1); }

}  // namespace

template <int Order>
StateMatrix<Order> process_covariance(double dt_s, const ProcessNoise& noise) {
  // Per axis, white noise of density q on derivative n - 1 gives
  // Q_ij = q dt^(2n-1-i-j) / ((2n-1-i-j) (n-1-i)! (n-1-j)!).
  constexpr int n = Order;
  Eigen::Matrix<double, Order, Order> axis;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const int p = 2 * n - 1 - i - j;
      axis(i, j) = noise.density * std::pow(dt_s, p) / (p * factorial(n - 1 - i) * factorial(n - 1 - j));
    }
  }
  const double s2 = noise.impulse_sigma * noise.impulse_sigma;
  axis(0, 0) += s2 * dt_s * dt_s / 3.0;
  axis(0, 1) += s2 * dt_s / 2.0;
  axis(1, 0) += s2 * dt_s / 2.0;
  axis(1, 1) += s2;
  StateMatrix<Order> out = StateMatrix<Order>::Zero();
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) out.template block<3, 3>(3 * i, 3 * j).diagonal().setConstant(axis(i, j));
  }
  return out;
}

template StateMatrix<2> process_covariance<2>(double, const ProcessNoise&);
template StateMatrix<3> process_covariance<3>(double, const ProcessNoise&);

Eigen::Quaterniond exp_quaternion(const Eigen::Vector3d& v) {
  const double angle = v.norm();
  if (angle < kSmallAngleRad) return Eigen::Quaterniond(1.0, 0.5 * v.x(), 0.5 * v.y(), 0.5 * v.z()).normalized();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, v / angle));
}

Eigen::Vector3d log_quaternion(const Eigen::Quaterniond& q_in) {
  const Eigen::Quaterniond q = canonical(q_in);
  const double s = q.vec().norm();
  if (s < 0.5 * kSmallAngleRad) return 2.0 * q.vec() / q.w();
  return (2.0 * std::atan2(s, q.w()) / s) * q.vec();
}

Eigen::Matrix3d right_jacobian(const Eigen::Vector3d& v) {
  const double a = v.norm();
  const Eigen::Matrix3d k = skew(v);
  if (a < kSmallAngleRad) return Eigen::Matrix3d::Identity() - 0.5 * k;
  return Eigen::Matrix3d::Identity() - ((1.0 - std::cos(a)) / (a * a)) * k + ((a - std::sin(a)) / (a * a * a)) * k * k;
}

Eigen::Quaterniond canonical(const Eigen::Quaterniond& q) {
  // The first non-zero coefficient (w, x, y, z) made positive: negation is exact, so q and -q map to
  // the same bits.
  const double c[4] = {q.w(), q.x(), q.y(), q.z()};
  for (double v : c) {
    if (v != 0.0) return v > 0.0 ? q : Eigen::Quaterniond(-q.w(), -q.x(), -q.y(), -q.z());
  }
  return q;
}

LinearKinematics::Mean LinearKinematics::propagate(const Mean& m, double dt_s) {
  return {m.position_m + dt_s * m.velocity_mps + (0.5 * dt_s * dt_s) * m.acceleration_mps2,
          m.velocity_mps + dt_s * m.acceleration_mps2, m.acceleration_mps2};
}

LinearKinematics::Jacobian LinearKinematics::transition(const Mean&, double dt_s) {
  Jacobian f = Jacobian::Identity();
  f.block<3, 3>(0, 3).diagonal().setConstant(dt_s);
  f.block<3, 3>(3, 6).diagonal().setConstant(dt_s);
  f.block<3, 3>(0, 6).diagonal().setConstant(0.5 * dt_s * dt_s);
  return f;
}

LinearKinematics::Mean LinearKinematics::inject(const Mean& m, const Error& dx) {
  return {m.position_m + dx.segment<3>(0), m.velocity_mps + dx.segment<3>(3), m.acceleration_mps2 + dx.segment<3>(6)};
}

RotationalKinematics::Mean RotationalKinematics::propagate(const Mean& m, double dt_s) {
  return {canonical((m.attitude * exp_quaternion(dt_s * m.rate_radps)).normalized()), m.rate_radps};
}

RotationalKinematics::Jacobian RotationalKinematics::transition(const Mean& m, double dt_s) {
  const Eigen::Vector3d step = dt_s * m.rate_radps;
  Jacobian f = Jacobian::Identity();
  f.topLeftCorner<3, 3>() = exp_quaternion(step).toRotationMatrix().transpose();
  f.topRightCorner<3, 3>() = dt_s * right_jacobian(step);
  return f;
}

Eigen::Vector3d RotationalKinematics::residual(const Mean& m, const Measurement& z) {
  return log_quaternion(m.attitude.conjugate() * z);
}

RotationalKinematics::Mean RotationalKinematics::inject(const Mean& m, const Error& dx) {
  return {canonical((m.attitude * exp_quaternion(dx.head<3>())).normalized()), m.rate_radps + dx.tail<3>()};
}

RotationalKinematics::Jacobian RotationalKinematics::reset_jacobian(const Error& dx) {
  Jacobian g = Jacobian::Identity();
  g.topLeftCorner<3, 3>() -= 0.5 * skew(dx.head<3>());
  return g;
}

}  // namespace pogo::estimator
