#pragma once
// The planar counterpart of the geometric controller, as the paper's section V study uses it:
//   f_des = m (Kp_x e_x + Kd_x e_vx,  Kp_z e_z + Kd_z e_vz + g)      (e = goal - state)
//   thrust = b3 . f_des,  theta_d = atan2(-f_des_x, f_des_z),
//   tau = I (K_theta wrap(theta_d - theta) + K_omega (0 - theta')).
// With keep_upright, f_des_z is kept at >= 5 % of the weight, as in the 3-D controller: a demand to
// fall faster than gravity (after an undamped rebound, say) then no longer turns theta_d upside down.
// The authors' simulator has no such guard, so its reproduction turns it off.

#include "pogo/model/planar_plant.hpp"

namespace pogo::control {

struct PlanarGains {
  double kp_x = 1.0;      ///< [1/s^2]
  double kd_x = 3.0;      ///< [1/s]
  double kp_z = 1.5;      ///< [1/s^2]
  double kd_z = 3.0;      ///< [1/s]
  double k_theta = 20.0;  ///< [1/s^2]
  double k_omega = 10.0;  ///< [1/s]
  void validate() const;
};

struct PlanarWrench {
  double thrust_n = 0.0;
  double torque_nm = 0.0;
  double theta_setpoint_rad = 0.0;
};

class PlanarController {
 public:
  PlanarController(const PlanarGains& gains, double mass_kg, double inertia_kgm2, double gravity_mps2,
                   bool keep_upright = true);

  /// Position control towards (goal_x, goal_z) at rest.
  PlanarWrench position(const model::PlanarState& s, double goal_x_m, double goal_z_m) const;
  /// Attitude-only control: track theta_d with the given collective thrust.
  PlanarWrench attitude(const model::PlanarState& s, double theta_setpoint_rad, double thrust_n) const;

 private:
  PlanarGains k_;
  double m_;
  double inertia_;
  double g_;
  bool keep_upright_;
};

}  // namespace pogo::control
