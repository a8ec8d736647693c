#include "pogo/control/planar_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pogo::control {

void PlanarGains::validate() const {
  const double all[] = {kp_x, kd_x, kp_z, kd_z, k_theta, k_omega};
  for (double v : all) {
    if (!std::isfinite(v) || v < 0.0) throw std::invalid_argument("planar controller gains must be non-negative and finite");
  }
}

PlanarController::PlanarController(const PlanarGains& gains, double mass_kg, double inertia_kgm2, double gravity_mps2,
                                   bool keep_upright)
    : k_(gains), m_(mass_kg), inertia_(inertia_kgm2), g_(gravity_mps2), keep_upright_(keep_upright) {
  k_.validate();
  if (!(m_ > 0.0) || !(inertia_ > 0.0) || !(g_ > 0.0)) {
    throw std::invalid_argument("PlanarController: mass, inertia and gravity must be positive");
  }
}

PlanarWrench PlanarController::attitude(const model::PlanarState& s, double theta_setpoint_rad, double thrust_n) const {
  const double error = std::remainder(theta_setpoint_rad - s.theta_rad, 2.0 * M_PI);
  return PlanarWrench{thrust_n, inertia_ * (k_.k_theta * error - k_.k_omega * s.omega_radps), theta_setpoint_rad};
}

PlanarWrench PlanarController::position(const model::PlanarState& s, double goal_x_m, double goal_z_m) const {
  const double fx = m_ * (k_.kp_x * (goal_x_m - s.x_m) - k_.kd_x * s.vx_mps);
  double fz = m_ * (k_.kp_z * (goal_z_m - s.z_m) - k_.kd_z * s.vz_mps + g_);
  if (keep_upright_) fz = std::max(fz, 0.05 * m_ * g_);
  const double thrust = -std::sin(s.theta_rad) * fx + std::cos(s.theta_rad) * fz;
  return attitude(s, std::atan2(-fx, fz), thrust);
}

}  // namespace pogo::control
