#include "pogo/estimator/half_filter.hpp"

#include <Eigen/Cholesky>

namespace pogo::estimator {

template <class K>
HalfFilter<K>::HalfFilter(double measurement_sigma, double flight_density, double impact_sigma)
    : measurement_covariance_(Eigen::Matrix3d::Identity() * (measurement_sigma * measurement_sigma)),
      flight_{flight_density, 0.0},
      impact_{flight_density, impact_sigma} {}

template <class K>
void HalfFilter<K>::start(const Measurement& z, const DerivativeSigmas& sigmas) {
  mean_ = K::start(z);
  covariance_.setZero();
  covariance_.template topLeftCorner<3, 3>() = measurement_covariance_;
  for (int i = 0; i < sigmas.size(); ++i) {
    covariance_.template block<3, 3>(3 * (i + 1), 3 * (i + 1)).diagonal().setConstant(sigmas[i] * sigmas[i]);
  }
}

template <class K>
typename HalfFilter<K>::Candidate HalfFilter<K>::update(double dt_s, const Measurement& z,
                                                       const ProcessNoise& noise) const {
  constexpr int n = 3 * K::kOrder;
  const Covariance f = K::transition(mean_, dt_s);
  const Covariance p = f * covariance_ * f.transpose() + process_covariance<K::kOrder>(dt_s, noise);
  const Mean prior = K::propagate(mean_, dt_s);
  const Eigen::Vector3d r = K::residual(prior, z);
  const Eigen::Matrix3d s = p.template topLeftCorner<3, 3>() + measurement_covariance_;
  const Eigen::LLT<Eigen::Matrix3d> llt(s);  // s >= R > 0: always positive definite
  Candidate c;
  c.nis = r.dot(llt.solve(r));
  const Eigen::Matrix<double, n, 3> gain = llt.solve(p.template topRows<3>()).transpose();
  const typename K::Error dx = gain * r;
  // Joseph form: stays symmetric and positive semi-definite with gains near 1 (after an impact).
  Covariance ikh = Covariance::Identity();
  ikh.template leftCols<3>() -= gain;
  const Covariance posterior = ikh * p * ikh.transpose() + gain * measurement_covariance_ * gain.transpose();
  const Covariance g = K::reset_jacobian(dx);
  c.mean = K::inject(prior, dx);
  c.covariance = g * posterior * g.transpose();
  return c;
}

template <class K>
typename HalfFilter<K>::Candidate HalfFilter<K>::fuse(double dt_s, const Measurement& z, double gate_nis, bool impact_possible) const {
  Candidate c = update(dt_s, z, flight_);
  if (c.nis <= gate_nis || !impact_possible || impact_.impulse_sigma == 0.0) return c;
  c = update(dt_s, z, impact_);
  c.impact = true;
  return c;
}

template <class K>
void HalfFilter<K>::commit(const Candidate& c) {
  mean_ = c.mean;
  covariance_ = c.covariance;
}

template class HalfFilter<LinearKinematics>;
template class HalfFilter<RotationalKinematics>;

}  // namespace pogo::estimator
