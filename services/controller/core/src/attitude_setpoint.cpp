#include "pogo/controller/attitude_setpoint.hpp"

#include <cmath>

namespace pogo::controller {

double heading_rad(const Eigen::Matrix3d& r) { return std::atan2(r(1, 0), r(0, 0)); }

double wrap_rad(double angle_rad) { return std::remainder(angle_rad, 2.0 * M_PI); }

RollPitch roll_pitch_at_heading(const Eigen::Vector3d& b3_desired, double heading, double max_tilt_rad) {
  RollPitch out;
  Eigen::Vector3d b3 = b3_desired;
  const double horizontal = std::hypot(b3.x(), b3.y());
  const double tilt = std::atan2(horizontal, b3.z());
  if (tilt > max_tilt_rad) {
    // Straight down has no direction to lean in: level is the only safe answer.
    const double scale = horizontal > 0.0 ? std::sin(max_tilt_rad) / horizontal : 0.0;
    b3 = horizontal > 0.0 ? Eigen::Vector3d(b3.x() * scale, b3.y() * scale, std::cos(max_tilt_rad))
                          : Eigen::Vector3d::UnitZ();
    out.tilt_limited = true;
  }
  // Rot_z(-heading) b3 = Ry(pitch) Rx(roll) e3 = (cos(roll) sin(pitch), -sin(roll), cos(roll) cos(pitch)).
  const double c = std::cos(heading);
  const double s = std::sin(heading);
  const double vx = c * b3.x() + s * b3.y();
  const double vy = -s * b3.x() + c * b3.y();
  const double vz = b3.z();
  out.pitch_rad = std::atan2(vx, vz);
  out.roll_rad = std::atan2(-vy, std::hypot(vx, vz));
  return out;
}

}  // namespace pogo::controller
