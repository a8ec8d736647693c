#include "pogo/control/bounce_hover_controller.hpp"

#include <cmath>

namespace pogo::control {

namespace {

BounceHoverParams for_variant(BounceHoverParams p, Variant v) {
  p.reengage = v == Variant::kNotebook ? Reengage::kTouchdown : Reengage::kRebound;
  return p;
}

}  // namespace

PlanarBounceHoverController::PlanarBounceHoverController(const PlanarGains& gains, const BounceHoverParams& bhc,
                                                         const model::PlanarParams& vehicle, Variant variant)
    : control_(gains, vehicle.mass_kg, vehicle.inertia_kgm2, vehicle.gravity_mps2, variant == Variant::kPaper),
      logic_(for_variant(bhc, variant)),
      allocation_(model::planar_allocation(vehicle)),
      variant_(variant) {}

PlanarCommand PlanarBounceHoverController::update(const model::PlanarState& s, double goal_x_m, double goal_z_m,
                                                  bool bounce_enabled) {
  Observation obs;
  obs.position_m = Eigen::Vector3d(s.x_m, 0.0, s.z_m);
  obs.velocity_mps = Eigen::Vector3d(s.vx_mps, 0.0, s.vz_mps);
  obs.body_axis_up = std::cos(s.theta_rad);
  obs.rate_norm_radps = std::abs(s.omega_radps);
  const Decision d = logic_.update(obs, Eigen::Vector3d(goal_x_m, 0.0, goal_z_m), bounce_enabled);

  PlanarCommand out;
  out.phase = d.phase;
  const double descend_thrust = logic_.params().descend_thrust_n;
  if (d.position_control) {
    out.wrench = control_.position(s, goal_x_m, goal_z_m);
  } else if (variant_ == Variant::kNotebook) {
    out.wrench = control_.position(s, goal_x_m, goal_z_m);
    out.wrench.thrust_n = descend_thrust;
  } else {
    out.wrench = control_.attitude(s, 0.0, descend_thrust);
  }
  const Eigen::Vector2d w(out.wrench.thrust_n, out.wrench.torque_nm);
  out.rotor_n = variant_ == Variant::kNotebook ? allocation_.unlimited(w) : allocation_.attitude_priority(w);
  return out;
}

BounceHoverController::BounceHoverController(const GeometricGains& gains, const BounceHoverParams& bhc,
                                             const model::QuadParams& vehicle)
    : control_(gains, vehicle.mass_kg, vehicle.inertia_kgm2, vehicle.gravity_mps2),
      logic_(bhc),
      allocation_(model::quad_allocation(vehicle)) {}

QuadCommand BounceHoverController::update(const model::RigidState& s, const Eigen::Vector3d& goal_m, double yaw_rad,
                                          bool bounce_enabled) {
  Observation obs;
  obs.position_m = s.position_m;
  obs.velocity_mps = s.velocity_mps;
  obs.body_axis_up = (s.attitude * Eigen::Vector3d::UnitZ()).z();
  obs.rate_norm_radps = s.angular_velocity_radps.norm();
  const Decision d = logic_.update(obs, goal_m, bounce_enabled);

  QuadCommand out;
  out.phase = d.phase;
  out.wrench = d.position_control
                   ? control_.position(s, goal_m, yaw_rad)
                   : control_.attitude(s, GeometricController::level(yaw_rad), logic_.params().descend_thrust_n);
  Eigen::Vector4d w;
  w << out.wrench.thrust_n, out.wrench.torque_nm;
  out.rotor_n = allocation_.attitude_priority(w);
  return out;
}

}  // namespace pogo::control
