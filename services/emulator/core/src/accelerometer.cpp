#include "pogo/emulator/accelerometer.hpp"

#include <cmath>
#include <stdexcept>

namespace pogo::emulator {

Accelerometer::Accelerometer(double gravity_mps2, const Eigen::Vector3d& at_rest_g) : gravity_mps2_(gravity_mps2), out_g_(at_rest_g) {
  if (!(std::isfinite(gravity_mps2) && gravity_mps2 > 0.0)) throw std::invalid_argument("the accelerometer needs a positive gravity");
  const double ohm = std::tan(M_PI * kCutoffHz / kSampleHz);
  const double q = 2.0 * std::cos(M_PI / 4.0);  // the second-order Butterworth's pole pair: 1 / Q = sqrt(2)
  const double c = 1.0 + q * ohm + ohm * ohm;
  b0_ = ohm * ohm / c;
  b1_ = 2.0 * b0_;
  b2_ = b0_;
  a1_ = 2.0 * (ohm * ohm - 1.0) / c;
  a2_ = (1.0 - q * ohm + ohm * ohm) / c;
  // Settled: a constant input x gives w = x / (1 + a1 + a2) at every delay, and y = x (unit gain at DC).
  const Eigen::Vector3d w = at_rest_g / (1.0 + a1_ + a2_);
  w_ = {w, w};
}

const Eigen::Vector3d& Accelerometer::sample(const Eigen::Vector3d& specific_force_mps2) {
  const Eigen::Vector3d x = (specific_force_mps2 / gravity_mps2_).cwiseMax(-kRangeG).cwiseMin(kRangeG);
  const Eigen::Vector3d w = x - a1_ * w_[0] - a2_ * w_[1];
  out_g_ = b0_ * w + b1_ * w_[0] + b2_ * w_[1];
  w_[1] = w_[0];
  w_[0] = w;
  return out_g_;
}

}  // namespace pogo::emulator
