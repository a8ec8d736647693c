#include "pogo/model/params.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pogo::model {
namespace {

void require(bool ok, const char* field, const char* rule) {
  if (!ok) throw std::invalid_argument(std::string(field) + " " + rule);
}
bool pos(double v) { return std::isfinite(v) && v > 0.0; }
bool nonneg(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace

void PogoParams::validate() const {
  require(pos(spring_k_npm), "pogo.spring_k_npm", "must be positive and finite");
  require(nonneg(damping_nspm), "pogo.damping_nspm", "must be non-negative and finite");
  require(pos(rest_length_m), "pogo.rest_length_m", "must be positive and finite");
  require(pos(min_length_m), "pogo.min_length_m", "must be positive and finite");
  require(min_length_m < rest_length_m, "pogo.min_length_m", "must be below pogo.rest_length_m");
  require(nonneg(stop_restitution) && stop_restitution <= 1.0, "pogo.stop_restitution", "must be in [0, 1]");
}

void NoiseParams::validate() const {
  require(nonneg(rotor_sigma), "noise.rotor_sigma", "must be non-negative and finite");
  require(nonneg(ground_sigma_rad), "noise.ground_sigma_rad", "must be non-negative and finite");
  require(std::isfinite(rotor_interval_s) && rotor_interval_s > 0.0 && rotor_interval_s <= 1.0, "noise.rotor_interval_s",
          "must be in (0, 1] s");
}

void RotorPowerParams::validate() const {
  require(pos(air_density_kgpm3), "power.air_density_kgpm3", "must be positive and finite");
  require(pos(propeller_diameter_m), "power.propeller_diameter_m", "must be positive and finite");
  require(pos(figure_of_merit) && figure_of_merit <= 1.0, "power.figure_of_merit", "must be in (0, 1]");
  require(nonneg(idle_power_w), "power.idle_power_w", "must be non-negative and finite");
}

void PlanarParams::validate() const {
  require(pos(mass_kg), "vehicle.mass_kg", "must be positive and finite");
  require(pos(inertia_kgm2), "vehicle.inertia_kgm2", "must be positive and finite");
  require(pos(gravity_mps2), "vehicle.gravity_mps2", "must be positive and finite");
  require(pos(rotor_arm_m), "vehicle.rotor_arm_m", "must be positive and finite");
  require(pos(rotor_force_max_n), "vehicle.rotor_force_max_n", "must be positive and finite");
  require(nonneg(motor_time_constant_s), "vehicle.motor_time_constant_s", "must be non-negative and finite");
  pogo.validate();
  noise.validate();
  power.validate();
}

void QuadParams::validate() const {
  require(pos(mass_kg), "vehicle.mass_kg", "must be positive and finite");
  for (int i = 0; i < 3; ++i) require(pos(inertia_kgm2[i]), "vehicle.inertia_kgm2", "must be positive and finite");
  require(pos(gravity_mps2), "vehicle.gravity_mps2", "must be positive and finite");
  require(pos(arm_length_m), "vehicle.arm_length_m", "must be positive and finite");
  require(pos(thrust_to_torque_m), "vehicle.thrust_to_torque_m", "must be positive and finite");
  require(pos(rotor_force_max_n), "vehicle.rotor_force_max_n", "must be positive and finite");
  require(nonneg(motor_time_constant_s), "vehicle.motor_time_constant_s", "must be non-negative and finite");
  for (int i = 0; i < 3; ++i) require(nonneg(rotor_drag_kgprad[i]), "vehicle.rotor_drag_kgprad", "must be non-negative and finite");
  require(pos(thrust_coefficient_npradps2), "vehicle.thrust_coefficient_npradps2", "must be positive and finite");
  require(std::isfinite(thrust_scale) && thrust_scale >= 0.5 && thrust_scale <= 2.0, "vehicle.thrust_scale",
          "must be in [0.5, 2]");
  pogo.validate();
  noise.validate();
  power.validate();
}

}  // namespace pogo::model
