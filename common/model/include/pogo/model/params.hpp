#pragma once
// Physical parameters of the PogoDrone models. SI units throughout; the unit is in every name.
// Each struct's validate() throws std::invalid_argument naming the offending field, so a plant can
// never be built from an inconsistent set (Drake-style: constructors validate).

#include <Eigen/Core>

namespace pogo::model {

enum class Integrator { kEuler, kRk4 };

/// The pogo stick: a spring-damper along the body's -z axis (paper eq. 1) with a hard stop.
struct PogoParams {
  double spring_k_npm = 400.0;   ///< spring constant k [N/m]
  double damping_nspm = 1.0;     ///< damping factor b [N s/m]
  double rest_length_m = 0.05;   ///< natural length l0 [m], from the centre of mass to the foot
  double min_length_m = 0.01;    ///< hard stop l_min [m]
  double stop_restitution = 0.2; ///< coefficient of restitution of the hard stop [-]
  /// In flight the massless spring relaxes back to l0 with this time constant, b/k but at least 1 ms (a foot that
  /// leaves the ground does not snap back in one step) [s].
  double free_spring_relaxation_s() const { return damping_nspm / spring_k_npm > 1e-3 ? damping_nspm / spring_k_npm : 1e-3; }
  void validate() const;
};

/// Section V noise: multiplicative Gaussian on each rotor force, Gaussian on the ground-force direction.
struct NoiseParams {
  double rotor_sigma = 0.0;       ///< std. dev. of the relative rotor-force error [-]
  double ground_sigma_rad = 0.0;  ///< std. dev. of the ground-force direction error [rad]
  double rotor_interval_s = 1e-3; ///< each rotor's error is drawn once per interval and held over it [s]
  void validate() const;
};

/// The electrical power the rotors draw for a thrust, by momentum theory (see rotor_power.hpp): induced power
/// f^1.5 / sqrt(2 rho A) / FM per rotor, A the propeller's disk, plus the electronics' idle draw.
struct RotorPowerParams {
  double air_density_kgpm3 = 1.225;   ///< rho [kg/m^3]
  double propeller_diameter_m = 0.045;///< D; disk area A = pi D^2 / 4 [m]
  double figure_of_merit = 0.5;       ///< FM: ideal induced power over the shaft power, through the motor [-]
  double idle_power_w = 0.0;          ///< electronics with the motors off [W]
  void validate() const;
};

/// The planar (two-rotor) vehicle of the paper's section V study.
struct PlanarParams {
  double mass_kg = 0.05;
  double inertia_kgm2 = 0.001;        ///< about the axis normal to the plane, at the centre of mass
  double gravity_mps2 = 9.8;
  double rotor_arm_m = 0.032;         ///< rotors at x = -arm and +arm in the body frame
  double rotor_force_max_n = 1.0;     ///< per-rotor upper limit [N]
  double motor_time_constant_s = 0.0; ///< first-order motor lag; 0 = none
  PogoParams pogo;
  NoiseParams noise;
  RotorPowerParams power;
  void validate() const;
};

/// The 3-D quadrotor (Crazyflie 2.1 with the pogo stick), four rotors in X configuration.
struct QuadParams {
  double mass_kg = 0.033;
  Eigen::Vector3d inertia_kgm2{16.571710e-6, 16.655602e-6, 29.261652e-6};  ///< principal, body frame
  double gravity_mps2 = 9.81;
  double arm_length_m = 0.046;         ///< centre to rotor; the roll/pitch lever is arm / sqrt(2)
  double thrust_to_torque_m = 0.006993;///< yaw reaction torque per newton of thrust [N m / N]
  double rotor_force_max_n = 0.12;
  double motor_time_constant_s = 0.0;
  /// Rotor drag (blade flapping and induced drag), Foerster's model: F_body = -K (sum_i omega_i) v_body, K per body
  /// axis [kg/rad = N / ((rad/s) (m/s))]; zero: none.
  Eigen::Vector3d rotor_drag_kgprad = Eigen::Vector3d::Zero();
  double thrust_coefficient_npradps2 = 1.9e-8;  ///< f = k_f omega^2, for the rotor speeds the drag needs
  /// The rotors' real force over the force the plant's input says (the emulator: the measured PWM-to-thrust curve's at
  /// that PWM; `pogo sim`: the controller's commanded rotor force); applied before the lag, the noise and the
  /// rotor_force_max_n limit, which act on the real force; 1: as commanded [-].
  double thrust_scale = 1.0;
  PogoParams pogo;
  NoiseParams noise;
  RotorPowerParams power;
  void validate() const;
};

}  // namespace pogo::model
