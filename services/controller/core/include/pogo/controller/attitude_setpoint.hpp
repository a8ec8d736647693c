#pragma once
// Turning the geometric controller's R_d into what the firmware's legacy interface tracks.
//
// The firmware applies roll and pitch (ZYX) about its own current heading and steers the heading by a
// yaw rate. So only R_d's thrust direction b3_d matters off-board: it is re-expressed about the vehicle's
// heading. That gives R_d's own ZYX roll and pitch when the vehicle's heading equals R_d's ZYX yaw (psi_d
// up to second order in the tilt), and still tilts the right way while the yaw rate removes an error.

#include <Eigen/Core>

namespace pogo::controller {

/// The ZYX yaw of a body-to-world rotation.
double heading_rad(const Eigen::Matrix3d& body_to_world);

/// Into [-pi, pi].
double wrap_rad(double angle_rad);

struct RollPitch {
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  bool tilt_limited = false;  ///< b3_d lay outside the cone and was pulled onto it
};

/// Roll and pitch that point the body z axis along b3_desired (unit, world frame) at the given heading,
/// after pulling b3_desired into the cone of half-angle max_tilt_rad around up.
RollPitch roll_pitch_at_heading(const Eigen::Vector3d& b3_desired, double heading, double max_tilt_rad);

}  // namespace pogo::controller
