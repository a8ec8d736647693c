#pragma once
// The one test of a unit quaternion for attitudes that come from another process or a sensor.

#include <Eigen/Geometry>
#include <cmath>

namespace pogo::graph {

/// |norm - 1| accepted for an attitude. Mocap systems send single-precision quaternions (a relative error
/// near 1e-7); anything past 1e-3 is a decoding or conversion bug, which renormalising would hide.
inline constexpr double kUnitQuaternionTolerance = 1e-3;

inline bool is_unit_quaternion(const Eigen::Quaterniond& q, double tolerance = kUnitQuaternionTolerance) {
  return q.coeffs().allFinite() && std::abs(q.norm() - 1.0) <= tolerance;
}

}  // namespace pogo::graph
