#include "pogo/control/geometric_controller.hpp"

#include <cmath>
#include <stdexcept>

namespace pogo::control {
namespace {

Eigen::Vector3d vee(const Eigen::Matrix3d& m) { return {m(2, 1), m(0, 2), m(1, 0)}; }

}  // namespace

void GeometricGains::validate() const {
  const Eigen::Vector3d all[] = {kp_pos_1ps2, kd_pos_1ps, k_rot_nmprad, k_rate_nmsprad};
  for (const auto& v : all) {
    if (!v.allFinite() || (v.array() < 0.0).any()) throw std::invalid_argument("geometric gains must be non-negative and finite");
  }
}

GeometricController::GeometricController(const GeometricGains& gains, double mass_kg,
                                         const Eigen::Vector3d& inertia_kgm2, double gravity_mps2)
    : k_(gains), m_(mass_kg), inertia_(inertia_kgm2), g_(gravity_mps2) {
  k_.validate();
  if (!(m_ > 0.0) || !(g_ > 0.0) || !inertia_.allFinite() || (inertia_.array() <= 0.0).any()) {
    throw std::invalid_argument("GeometricController: mass, inertia and gravity must be positive");
  }
}

Eigen::Matrix3d GeometricController::level(double yaw_rad) {
  return Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

AttitudeWrench GeometricController::attitude(const model::RigidState& s, const Eigen::Matrix3d& rd, double thrust_n) const {
  const Eigen::Matrix3d r = s.attitude.toRotationMatrix();
  const Eigen::Vector3d& w = s.angular_velocity_radps;
  const Eigen::Vector3d e_rot = 0.5 * vee(rd.transpose() * r - r.transpose() * rd);
  AttitudeWrench out;
  out.thrust_n = thrust_n;
  out.torque_nm = -k_.k_rot_nmprad.cwiseProduct(e_rot) - k_.k_rate_nmsprad.cwiseProduct(w) +
                  w.cross(inertia_.cwiseProduct(w));
  out.attitude_setpoint = rd;
  return out;
}

AttitudeWrench GeometricController::position(const model::RigidState& s, const Eigen::Vector3d& goal_m, double yaw_rad) const {
  Eigen::Vector3d force = m_ * (k_.kp_pos_1ps2.cwiseProduct(goal_m - s.position_m) -
                                k_.kd_pos_1ps.cwiseProduct(s.velocity_mps) + g_ * Eigen::Vector3d::UnitZ());
  // A demand to accelerate down faster than gravity cannot be met by thrust; keeping b3_d in the upper
  // hemisphere stops the setpoint from flipping the vehicle over.
  force.z() = std::max(force.z(), 0.05 * m_ * g_);
  const Eigen::Vector3d b3d = force.normalized();
  const Eigen::Vector3d heading(std::cos(yaw_rad), std::sin(yaw_rad), 0.0);
  const Eigen::Vector3d b2d = b3d.cross(heading).normalized();
  Eigen::Matrix3d rd;
  rd.col(0) = b2d.cross(b3d);
  rd.col(1) = b2d;
  rd.col(2) = b3d;
  const double thrust = force.dot(s.attitude * Eigen::Vector3d::UnitZ());
  return attitude(s, rd, thrust);
}

}  // namespace pogo::control
