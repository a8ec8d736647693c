// Writing a 3-D plant file: what load_quad_study reads back is what was written, field for field.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>
#include <yaml-cpp/yaml.h>

#include "pogo/config/param_file.hpp"
#include "pogo/sim/study_params.hpp"
#include "sim_test_support.hpp"

namespace pogo {
namespace {

using config::ParamFile;

sim::QuadStudy reload(const std::string& text) { return sim::load_quad_study(ParamFile::from_string(text, "written.yaml")); }

// Every field of a QuadStudy, exactly (no tolerance: the numbers must round-trip bit for bit).
void expect_same(const sim::QuadStudy& a, const sim::QuadStudy& b) {
  const model::QuadParams& v = a.vehicle;
  const model::QuadParams& w = b.vehicle;
  EXPECT_EQ(v.mass_kg, w.mass_kg);
  EXPECT_EQ(v.inertia_kgm2, w.inertia_kgm2);
  EXPECT_EQ(v.gravity_mps2, w.gravity_mps2);
  EXPECT_EQ(v.arm_length_m, w.arm_length_m);
  EXPECT_EQ(v.thrust_to_torque_m, w.thrust_to_torque_m);
  EXPECT_EQ(v.rotor_force_max_n, w.rotor_force_max_n);
  EXPECT_EQ(v.motor_time_constant_s, w.motor_time_constant_s);
  EXPECT_EQ(v.thrust_scale, w.thrust_scale);
  EXPECT_EQ(v.rotor_drag_kgprad, w.rotor_drag_kgprad);
  EXPECT_EQ(v.thrust_coefficient_npradps2, w.thrust_coefficient_npradps2);
  EXPECT_EQ(v.pogo.spring_k_npm, w.pogo.spring_k_npm);
  EXPECT_EQ(v.pogo.damping_nspm, w.pogo.damping_nspm);
  EXPECT_EQ(v.pogo.rest_length_m, w.pogo.rest_length_m);
  EXPECT_EQ(v.pogo.min_length_m, w.pogo.min_length_m);
  EXPECT_EQ(v.pogo.stop_restitution, w.pogo.stop_restitution);
  EXPECT_EQ(v.noise.rotor_sigma, w.noise.rotor_sigma);
  EXPECT_EQ(v.noise.ground_sigma_rad, w.noise.ground_sigma_rad);
  EXPECT_EQ(v.noise.rotor_interval_s, w.noise.rotor_interval_s);
  EXPECT_EQ(v.power.air_density_kgpm3, w.power.air_density_kgpm3);
  EXPECT_EQ(v.power.propeller_diameter_m, w.power.propeller_diameter_m);
  EXPECT_EQ(v.power.figure_of_merit, w.power.figure_of_merit);
  EXPECT_EQ(v.power.idle_power_w, w.power.idle_power_w);
  EXPECT_EQ(a.gains.kp_pos_1ps2, b.gains.kp_pos_1ps2);
  EXPECT_EQ(a.gains.kd_pos_1ps, b.gains.kd_pos_1ps);
  EXPECT_EQ(a.gains.k_rot_nmprad, b.gains.k_rot_nmprad);
  EXPECT_EQ(a.gains.k_rate_nmsprad, b.gains.k_rate_nmsprad);
  EXPECT_EQ(a.bhc.sphere_radius_m, b.bhc.sphere_radius_m);
  EXPECT_EQ(a.bhc.max_rate_radps, b.bhc.max_rate_radps);
  EXPECT_EQ(a.bhc.max_speed_mps, b.bhc.max_speed_mps);
  EXPECT_EQ(a.bhc.rest_length_m, b.bhc.rest_length_m);
  EXPECT_EQ(a.bhc.min_length_m, b.bhc.min_length_m);
  EXPECT_EQ(a.bhc.descend_thrust_n, b.bhc.descend_thrust_n);
  EXPECT_EQ(a.bhc.reengage, b.bhc.reengage);
  EXPECT_EQ(a.scenario.start_m, b.scenario.start_m);
  EXPECT_EQ(a.scenario.goal_m, b.scenario.goal_m);
  EXPECT_EQ(a.scenario.yaw_rad, b.scenario.yaw_rad);
  EXPECT_EQ(a.scenario.t_final_s, b.scenario.t_final_s);
  EXPECT_EQ(a.scenario.dt_s, b.scenario.dt_s);
  EXPECT_EQ(a.scenario.integrator, b.scenario.integrator);
}

// The sections and keys of a YAML text, in its order ("section.key").
std::vector<std::string> keys_of(const std::string& text) {
  std::vector<std::string> out;
  for (const auto& section : YAML::Load(text)) {
    const std::string name = section.first.as<std::string>();
    out.push_back(name);
    for (const auto& key : section.second) out.push_back(name + "." + key.first.as<std::string>());
  }
  return out;
}

std::string shipped_text() {
  std::ifstream in(sim::params_dir() / "crazyflie21_pogo.yaml");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string line_of(const std::string& text, const std::string& start) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(start, 0) == 0) return line;
  }
  return "(no line starts with '" + start + "')";
}

TEST(StudyWriter, TheShippedFileRoundTripsFieldForField) {
  const sim::QuadStudy shipped = test::quad_study();
  const std::string text = sim::write_quad_study(shipped);
  expect_same(shipped, reload(text));
  // Written once more from what it read: the same text.
  EXPECT_EQ(sim::write_quad_study(reload(text)), text);
}

TEST(StudyWriter, WritesTheShippedFilesSectionsAndKeysInItsOrder) {
  // The loader needs every key and refuses others, so a load proves the set; this checks the order too.
  EXPECT_EQ(keys_of(sim::write_quad_study(test::quad_study())), keys_of(shipped_text()));
}

TEST(StudyWriter, ModifiedValuesSurviveTheRoundTrip) {
  sim::QuadStudy study = test::quad_study();
  study.vehicle.pogo.spring_k_npm = 401.25;
  study.vehicle.thrust_scale = 1.0 / 1.1;         // not a short decimal: every digit must survive
  study.vehicle.mass_kg = 0.1 + 0.2;              // 0.30000000000000004
  study.vehicle.rotor_drag_kgprad = {9.1785e-7, 9.1785e-7, 10.311e-7};
  study.gains.k_rot_nmprad.z() = 3.0;             // a whole number
  study.scenario.yaw_rad = -M_PI;
  study.scenario.integrator = model::Integrator::kEuler;
  study.scenario.dt_s = 1e-4;
  const std::string text = sim::write_quad_study(study);
  const sim::QuadStudy back = reload(text);
  expect_same(study, back);
  EXPECT_EQ(back.vehicle.pogo.spring_k_npm, 401.25);
  EXPECT_EQ(line_of(text, "  spring_k_npm:"), "  spring_k_npm: 401.25");
  EXPECT_EQ(line_of(text, "  integrator:"), "  integrator: euler");
  EXPECT_EQ(line_of(text, "  k_rot_nmprad:"), "  k_rot_nmprad: [0.007, 0.007, 3.0]");
}

TEST(StudyWriter, ACommentGoesOnItsKeysLine) {
  const std::string text = sim::write_quad_study(
      test::quad_study(), {{"vehicle.thrust_scale", "fitted to flight 12"}, {"pogo.spring_k_npm", "measured"}, {"bhc", "as shipped"}});
  EXPECT_EQ(line_of(text, "  thrust_scale:"), "  thrust_scale: 1.0  # fitted to flight 12");
  EXPECT_EQ(line_of(text, "  spring_k_npm:"), "  spring_k_npm: 394.58  # measured");
  EXPECT_EQ(line_of(text, "bhc:"), "bhc:  # as shipped");
  EXPECT_EQ(line_of(text, "  damping_nspm:"), "  damping_nspm: 0.8") << "no comment where none was given";
  expect_same(test::quad_study(), reload(text));
}

TEST(StudyWriter, RefusesWhatItCannotWrite) {
  EXPECT_THROW(sim::write_quad_study(test::quad_study(), {{"vehicle.thrust_scael", "typo"}}), std::invalid_argument);
  EXPECT_THROW(sim::write_quad_study(test::quad_study(), {{"bhc.rest_length_m", "not written"}}), std::invalid_argument);
  EXPECT_THROW(sim::write_quad_study(test::quad_study(), {{"pogo.spring_k_npm", "two\nlines"}}), std::invalid_argument);
  sim::QuadStudy bad = test::quad_study();
  bad.vehicle.pogo.spring_k_npm = INFINITY;
  try {
    sim::write_quad_study(bad);
    FAIL() << "an infinite spring written";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pogo.spring_k_npm"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pogo
