// Writing a 3-D plant file (the inverse of load_quad_study): a parameter-identification tool's output.
#include <charconv>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>

#include "pogo/sim/study_params.hpp"

namespace pogo::sim {
namespace {

// std::to_chars' shortest form reads back to the same double; a whole number gets ".0" so that it reads as one.
std::string number(double v, const std::string& key) {
  if (!std::isfinite(v)) throw std::invalid_argument("write_quad_study: " + key + " is not finite");
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  if (ec != std::errc()) throw std::invalid_argument("write_quad_study: " + key + " cannot be formatted");
  std::string out(buf, end);
  if (out.find_first_of(".e") == std::string::npos) out += ".0";
  return out;
}

class Writer {
 public:
  explicit Writer(const std::map<std::string, std::string>& comments) : comments_(comments) {}

  void section(const std::string& name) {
    section_ = name;
    out_ += name + ":";
    comment(name);
  }
  void value(const std::string& key, double v) { line(key, number(v, full(key))); }
  void vec3(const std::string& key, const Eigen::Vector3d& v) {
    const std::string k = full(key);
    line(key, "[" + number(v.x(), k) + ", " + number(v.y(), k) + ", " + number(v.z(), k) + "]");
  }
  void word(const std::string& key, const std::string& w) { line(key, w); }

  std::string finish() const {
    for (const auto& [key, text] : comments_) {
      if (!written_.contains(key)) throw std::invalid_argument("write_quad_study: a comment on '" + key + "', which is not written");
    }
    return out_;
  }

 private:
  std::string full(const std::string& key) const { return section_ + "." + key; }

  void line(const std::string& key, const std::string& text) {
    out_ += "  " + key + ": " + text;
    comment(full(key));
  }

  void comment(const std::string& key) {
    written_.insert(key);
    if (const auto it = comments_.find(key); it != comments_.end()) {
      if (it->second.find_first_of("\r\n") != std::string::npos) {
        throw std::invalid_argument("write_quad_study: the comment on '" + key + "' has a line break");
      }
      out_ += "  # " + it->second;
    }
    out_ += "\n";
  }

  const std::map<std::string, std::string>& comments_;
  std::set<std::string> written_;
  std::string section_;
  std::string out_;
};

}  // namespace

// The keys load_quad_study reads, in deploy/params/crazyflie21_pogo.yaml's order.
std::string write_quad_study(const QuadStudy& study, const std::map<std::string, std::string>& comments) {
  Writer w(comments);
  const model::QuadParams& v = study.vehicle;
  w.section("vehicle");
  w.value("mass_kg", v.mass_kg);
  w.vec3("inertia_kgm2", v.inertia_kgm2);
  w.value("gravity_mps2", v.gravity_mps2);
  w.value("arm_length_m", v.arm_length_m);
  w.value("thrust_to_torque_m", v.thrust_to_torque_m);
  w.value("rotor_force_max_n", v.rotor_force_max_n);
  w.value("motor_time_constant_s", v.motor_time_constant_s);
  w.value("thrust_scale", v.thrust_scale);
  w.vec3("rotor_drag_kgprad", v.rotor_drag_kgprad);
  w.value("thrust_coefficient_npradps2", v.thrust_coefficient_npradps2);
  w.section("pogo");
  w.value("spring_k_npm", v.pogo.spring_k_npm);
  w.value("damping_nspm", v.pogo.damping_nspm);
  w.value("rest_length_m", v.pogo.rest_length_m);
  w.value("min_length_m", v.pogo.min_length_m);
  w.value("stop_restitution", v.pogo.stop_restitution);
  w.section("noise");
  w.value("rotor_sigma", v.noise.rotor_sigma);
  w.value("rotor_interval_s", v.noise.rotor_interval_s);
  w.value("ground_sigma_rad", v.noise.ground_sigma_rad);
  w.section("power");
  w.value("air_density_kgpm3", v.power.air_density_kgpm3);
  w.value("propeller_diameter_m", v.power.propeller_diameter_m);
  w.value("figure_of_merit", v.power.figure_of_merit);
  w.value("idle_power_w", v.power.idle_power_w);
  w.section("controller");
  w.vec3("kp_pos_1ps2", study.gains.kp_pos_1ps2);
  w.vec3("kd_pos_1ps", study.gains.kd_pos_1ps);
  w.vec3("k_rot_nmprad", study.gains.k_rot_nmprad);
  w.vec3("k_rate_nmsprad", study.gains.k_rate_nmsprad);
  w.section("bhc");
  w.value("sphere_radius_m", study.bhc.sphere_radius_m);
  w.value("max_rate_radps", study.bhc.max_rate_radps);
  w.value("max_speed_mps", study.bhc.max_speed_mps);
  w.value("descend_thrust_n", study.bhc.descend_thrust_n);
  const Scenario& s = study.scenario;
  w.section("scenario");
  w.vec3("start_m", s.start_m);
  w.vec3("goal_m", s.goal_m);
  w.value("yaw_rad", s.yaw_rad);
  w.value("t_final_s", s.t_final_s);
  w.value("dt_s", s.dt_s);
  w.word("integrator", s.integrator == model::Integrator::kRk4 ? "rk4" : "euler");
  return w.finish();
}

}  // namespace pogo::sim
