#include "pogo/sim/study_params.hpp"

#include <cstdlib>
#include <stdexcept>

#include "pogo/config/install_paths.hpp"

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

template <class Fn>
auto with_file_name(const config::ParamFile& file, Fn&& fn) {
  try {
    return fn();
  } catch (const std::invalid_argument& e) {
    throw ParamError(file.name() + ": " + e.what());
  }
}

}  // namespace

PlanarStudy load_planar_study(const config::ParamFile& file) {
  return with_file_name(file, [&] {
    Section root = file.root();
    PlanarStudy out;
    {
      Section v = root.section("vehicle");
      out.vehicle.mass_kg = v.positive("mass_kg");
      out.vehicle.inertia_kgm2 = v.positive("inertia_kgm2");
      out.vehicle.gravity_mps2 = v.positive("gravity_mps2");
      out.vehicle.rotor_arm_m = v.positive("rotor_arm_m");
      out.vehicle.rotor_force_max_n = v.positive("rotor_force_max_n");
      out.vehicle.motor_time_constant_s = v.nonneg("motor_time_constant_s");
      v.finish();
    }
    out.vehicle.pogo = read_pogo(root.section("pogo"));
    out.vehicle.noise = read_noise(root.section("noise"));
    {
      Section c = root.section("controller");
      out.gains.kp_x = c.nonneg("kp_x");
      out.gains.kd_x = c.nonneg("kd_x");
      out.gains.kp_z = c.nonneg("kp_z");
      out.gains.kd_z = c.nonneg("kd_z");
      out.gains.k_theta = c.nonneg("k_theta");
      out.gains.k_omega = c.nonneg("k_omega");
      c.finish();
    }
    out.bhc = read_bhc(root.section("bhc"), out.vehicle.pogo);
    {
      Section s = root.section("scenario");
      out.scenario.start_m = Eigen::Vector3d(s.finite("start_x_m"), 0.0, s.positive("start_z_m"));
      out.scenario.goal_m = Eigen::Vector3d(s.finite("goal_x_m"), 0.0, s.positive("goal_z_m"));
      read_timing(s, out.scenario);
      s.finish();
    }
    root.finish();
    out.vehicle.validate();
    return out;
  });
}

QuadStudy load_quad_study(const config::ParamFile& file) {
  return with_file_name(file, [&] {
    Section root = file.root();
    QuadStudy out;
    {
      Section v = root.section("vehicle");
      out.vehicle.mass_kg = v.positive("mass_kg");
      out.vehicle.inertia_kgm2 = v.vec3_positive("inertia_kgm2");
      out.vehicle.gravity_mps2 = v.positive("gravity_mps2");
      out.vehicle.arm_length_m = v.positive("arm_length_m");
      out.vehicle.thrust_to_torque_m = v.positive("thrust_to_torque_m");
      out.vehicle.rotor_force_max_n = v.positive("rotor_force_max_n");
      out.vehicle.motor_time_constant_s = v.nonneg("motor_time_constant_s");
      v.finish();
    }
    out.vehicle.pogo = read_pogo(root.section("pogo"));
    out.vehicle.noise = read_noise(root.section("noise"));
    {
      Section c = root.section("controller");
      out.gains.kp_pos_1ps2 = c.vec3_nonneg("kp_pos_1ps2");
      out.gains.kd_pos_1ps = c.vec3_nonneg("kd_pos_1ps");
      out.gains.k_rot_nmprad = c.vec3_nonneg("k_rot_nmprad");
      out.gains.k_rate_nmsprad = c.vec3_nonneg("k_rate_nmsprad");
      c.finish();
    }
    out.bhc = read_bhc(root.section("bhc"), out.vehicle.pogo);
    {
      Section s = root.section("scenario");
      out.scenario.start_m = s.vec3("start_m");
      out.scenario.goal_m = s.vec3("goal_m");
      out.scenario.yaw_rad = s.in_range("yaw_rad", -M_PI, M_PI);
      read_timing(s, out.scenario);
      s.finish();
    }
    root.finish();
    out.vehicle.validate();
    return out;
  });
}

std::filesystem::path params_dir() {
  if (const char* env = std::getenv("POGO_PARAMS_DIR"); env != nullptr && *env != '\0') return env;
  return config::deploy_dir() / "params";
}

}  // namespace pogo::sim
