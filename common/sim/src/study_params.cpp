#include "pogo/sim/study_params.hpp"

#include <cstdlib>
#include <stdexcept>

#include "pogo/config/install_paths.hpp"
#include "pogo/model/step_guard.hpp"

namespace pogo::sim {
namespace {

using config::ParamError;
using config::Section;

model::PogoParams read_pogo(Section s) {
  model::PogoParams p;
  p.spring_k_npm = s.positive("spring_k_npm");
  p.damping_nspm = s.nonneg("damping_nspm");
  p.rest_length_m = s.positive("rest_length_m");
  p.min_length_m = s.positive("min_length_m");
  p.stop_restitution = s.in_range("stop_restitution", 0.0, 1.0);
  if (p.min_length_m >= p.rest_length_m) s.fail("min_length_m", "must be below rest_length_m");
  s.finish();
  return p;
}

model::NoiseParams read_noise(Section s) {
  model::NoiseParams p;
  p.rotor_sigma = s.nonneg("rotor_sigma");
  p.ground_sigma_rad = s.nonneg("ground_sigma_rad");
  p.rotor_interval_s = s.in_range("rotor_interval_s", 1e-6, 1.0);
  s.finish();
  return p;
}

model::RotorPowerParams read_power(Section s) {
  model::RotorPowerParams p;
  p.air_density_kgpm3 = s.positive("air_density_kgpm3");
  p.propeller_diameter_m = s.positive("propeller_diameter_m");
  p.figure_of_merit = s.in_range("figure_of_merit", 0.01, 1.0);
  p.idle_power_w = s.nonneg("idle_power_w");
  s.finish();
  return p;
}

control::BounceHoverParams read_bhc(Section s, const model::PogoParams& pogo) {
  control::BounceHoverParams p;
  p.sphere_radius_m = s.positive("sphere_radius_m");
  p.max_rate_radps = s.positive("max_rate_radps");
  p.max_speed_mps = s.positive("max_speed_mps");
  p.descend_thrust_n = s.nonneg("descend_thrust_n");
  p.rest_length_m = pogo.rest_length_m;
  p.min_length_m = pogo.min_length_m;
  s.finish();
  return p;
}

model::Integrator read_integrator(Section& s) {
  return s.choice("integrator", {"euler", "rk4"}) == "rk4" ? model::Integrator::kRk4 : model::Integrator::kEuler;
}

void read_timing(Section& s, Scenario& out) {
  out.t_final_s = s.positive("t_final_s");
  out.dt_s = s.in_range("dt_s", 1e-6, 0.1);
  out.integrator = read_integrator(s);
}

// The sections every study file has, in one order; only the vehicle's, the controller's and the scenario's keys
// differ between the planar and the 3-D model (`vehicle`, `gains`, `scenario` read those).
template <class Study, class ReadVehicle, class ReadGains, class ReadScenario, class Check>
Study load_study(const config::ParamFile& file, ReadVehicle vehicle, ReadGains gains, ReadScenario scenario, Check check) {
  try {
    Section root = file.root();
    Study out;
    {
      Section v = root.section("vehicle");
      vehicle(v, out.vehicle);
      v.finish();
    }
    out.vehicle.pogo = read_pogo(root.section("pogo"));
    out.vehicle.noise = read_noise(root.section("noise"));
    out.vehicle.power = read_power(root.section("power"));
    {
      Section c = root.section("controller");
      gains(c, out.gains);
      c.finish();
    }
    out.bhc = read_bhc(root.section("bhc"), out.vehicle.pogo);
    {
      Section s = root.section("scenario");
      scenario(s, out.scenario);
      read_timing(s, out.scenario);
      s.finish();
    }
    root.finish();
    out.vehicle.validate();
    check(out);
    return out;
  } catch (const std::invalid_argument& e) {
    throw ParamError(file.name() + ": " + e.what());
  }
}

}  // namespace

PlanarStudy load_planar_study(const config::ParamFile& file) {
  return load_study<PlanarStudy>(
      file,
      [](Section& v, model::PlanarParams& out) {
        out.mass_kg = v.positive("mass_kg");
        out.inertia_kgm2 = v.positive("inertia_kgm2");
        out.gravity_mps2 = v.positive("gravity_mps2");
        out.rotor_arm_m = v.positive("rotor_arm_m");
        out.rotor_force_max_n = v.positive("rotor_force_max_n");
        out.motor_time_constant_s = v.nonneg("motor_time_constant_s");
      },
      [](Section& c, control::PlanarGains& out) {
        out.kp_x = c.nonneg("kp_x");
        out.kd_x = c.nonneg("kd_x");
        out.kp_z = c.nonneg("kp_z");
        out.kd_z = c.nonneg("kd_z");
        out.k_theta = c.nonneg("k_theta");
        out.k_omega = c.nonneg("k_omega");
      },
      [](Section& s, Scenario& out) {
        out.start_m = Eigen::Vector3d(s.finite("start_x_m"), 0.0, s.positive("start_z_m"));
        out.goal_m = Eigen::Vector3d(s.finite("goal_x_m"), 0.0, s.positive("goal_z_m"));
      },
      [](const PlanarStudy&) {});
}

QuadStudy load_quad_study(const config::ParamFile& file) {
  return load_study<QuadStudy>(
      file,
      [](Section& v, model::QuadParams& out) {
        out.mass_kg = v.positive("mass_kg");
        out.inertia_kgm2 = v.vec3_positive("inertia_kgm2");
        out.gravity_mps2 = v.positive("gravity_mps2");
        out.arm_length_m = v.positive("arm_length_m");
        out.thrust_to_torque_m = v.positive("thrust_to_torque_m");
        out.rotor_force_max_n = v.positive("rotor_force_max_n");
        out.motor_time_constant_s = v.nonneg("motor_time_constant_s");
        out.rotor_drag_kgprad = v.vec3_nonneg("rotor_drag_kgprad");
        out.thrust_coefficient_npradps2 = v.positive("thrust_coefficient_npradps2");
        out.thrust_scale = v.in_range("thrust_scale", 0.5, 2.0);
      },
      [](Section& c, control::GeometricGains& out) {
        out.kp_pos_1ps2 = c.vec3_nonneg("kp_pos_1ps2");
        out.kd_pos_1ps = c.vec3_nonneg("kd_pos_1ps");
        out.k_rot_nmprad = c.vec3_nonneg("k_rot_nmprad");
        out.k_rate_nmsprad = c.vec3_nonneg("k_rate_nmsprad");
      },
      [](Section& s, Scenario& out) {
        out.start_m = s.vec3("start_m");
        out.goal_m = s.vec3("goal_m");
        out.yaw_rad = s.in_range("yaw_rad", -M_PI, M_PI);
      },
      // The 3-D model has only the physical contact, so its step is checked at load; the planar file also serves the
      // notebook model (its own Euler, never refused), so run_planar checks the paper model's step instead.
      [](const QuadStudy& study) {
        model::check_step_resolves_contact(study.vehicle.pogo, study.vehicle.mass_kg, study.scenario.integrator,
                                           study.scenario.dt_s);
      });
}

std::filesystem::path params_dir() {
  if (const char* env = std::getenv("POGO_PARAMS_DIR"); env != nullptr && *env != '\0') return env;
  return config::deploy_dir() / "params";
}

}  // namespace pogo::sim
