#include "pogo/controller/params.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pogo::controller {
namespace {

using config::Section;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

bool positive(double v) { return std::isfinite(v) && v > 0.0; }
bool nonneg(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace

void LandParams::validate() const {
  require(positive(speed_mps), "land.speed_mps must be positive and finite");
  require(positive(landed_height_m), "land.landed_height_m must be positive and finite");
  require(positive(foot_loaded_height_m) && foot_loaded_height_m <= landed_height_m,
          "land.foot_loaded_height_m must be positive and at most land.landed_height_m");
  require(positive(touch_height_m), "land.touch_height_m must be positive and finite");
  require(positive(touch_speed_mps) && touch_speed_mps <= speed_mps, "land.touch_speed_mps must be positive and at most land.speed_mps");
  require(positive(approach_height_m), "land.approach_height_m must be positive and finite");
  require(positive(approach_settle_s), "land.approach_settle_s must be positive and finite");
  require(positive(stand_tolerance_m), "land.stand_tolerance_m must be positive and finite");
  require(std::isfinite(miss_below_m) && miss_below_m > stand_tolerance_m, "land.miss_below_m must be finite and above land.stand_tolerance_m");
  require(positive(held_s), "land.held_s must be positive and finite");
}

void Params::validate() const {
  require(!vehicle_ids.empty(), "vehicles.ids must name at least one vehicle");
  require(!goal_store.path.empty(), "goal_store.path must not be empty");
  require(nonneg(goal_store.resume_within_s), "goal_store.resume_within_s must be non-negative and finite");
  require(positive(mass_kg), "vehicle.mass_kg must be positive and finite");
  require(positive(gravity_mps2), "vehicle.gravity_mps2 must be positive and finite");
  require(gains.kp_pos_1ps2.allFinite() && (gains.kp_pos_1ps2.array() >= 0.0).all() && gains.kd_pos_1ps.allFinite() &&
              (gains.kd_pos_1ps.array() >= 0.0).all(),
          "position_gains must be non-negative and finite");
  bhc.validate();
  require(nonneg(heading.yaw_gain_1ps), "heading.yaw_gain_1ps must be non-negative and finite");
  require(positive(heading.max_yaw_rate_radps), "heading.max_yaw_rate_radps must be positive and finite");
  require(positive(limits.max_tilt_rad) && limits.max_tilt_rad < M_PI / 2,
          "limits.max_tilt_rad must be in (0, pi/2)");
  require(nonneg(limits.min_thrust_n) && std::isfinite(limits.max_thrust_n) && limits.max_thrust_n > limits.min_thrust_n,
          "limits: need 0 <= min_thrust_n < max_thrust_n");
  require(limits.max_thrust_n > mass_kg * gravity_mps2, "limits.max_thrust_n must exceed the weight");
  require(limits.goal_min_m.allFinite() && limits.goal_max_m.allFinite() &&
              (limits.goal_min_m.array() < limits.goal_max_m.array()).all(),
          "limits.goal_min_m must be below limits.goal_max_m in every axis");
  require(bhc.descend_thrust_n >= limits.min_thrust_n && bhc.descend_thrust_n <= limits.max_thrust_n,
          "bhc.descend_thrust_n must be inside the thrust limits");
  land.validate();
  for (std::size_t i = 0; i < stands.size(); ++i) {
    const std::string who = "stands[" + std::to_string(i) + "]";
    require(std::find(vehicle_ids.begin(), vehicle_ids.end(), stands[i].vehicle_id) != vehicle_ids.end(),
            who + ".vehicle_id " + std::to_string(stands[i].vehicle_id) + " is not in vehicles.ids");
    for (std::size_t j = 0; j < i; ++j) {
      require(stands[j].vehicle_id != stands[i].vehicle_id,
              who + ".vehicle_id: vehicle " + std::to_string(stands[i].vehicle_id) + " has two stands");
    }
    require(stands[i].position_m.allFinite() && stands[i].position_m.z() > land.landed_height_m,
            who + ".position_m must be finite and above land.landed_height_m");
  }
  require(positive(safety.max_state_age_s) && safety.max_state_age_s <= 1.0, "safety.max_state_age_s must be in (0, 1] s");
  require(std::isfinite(safety.safe_thrust_n) && safety.safe_thrust_n >= limits.min_thrust_n &&
              safety.safe_thrust_n <= limits.max_thrust_n,
          "safety.safe_thrust_n must be inside the thrust limits");
  require(safety.safe_thrust_n < mass_kg * gravity_mps2,
          "safety.safe_thrust_n must be below the weight (vehicle.mass_kg x vehicle.gravity_mps2), so the safe level sinks");
  require(nonneg(safety.touchdown_delay_s) && safety.touchdown_delay_s <= 0.1, "safety.touchdown_delay_s must be in [0, 0.1] s");
  require(nonneg(safety.safe_level_s) && safety.safe_level_s <= 10.0, "safety.safe_level_s must be in [0, 10] s");
  require(std::isfinite(safety.impact_g) && safety.impact_g > 1.0 && safety.impact_g <= 16.0,
          "safety.impact_g must be in (1, 16] g (1 g is the reading at rest)");
  require(nonneg(safety.felt_wait_s) && safety.felt_wait_s <= 3.0, "safety.felt_wait_s must be in [0, 3] s");
  require(nonneg(safety.estop_hold_s) && safety.estop_hold_s <= 60.0, "safety.estop_hold_s must be in [0, 60] s");
  battery.validate();
  takeoff.validate();
  require(positive(clock.max_offset_s) && clock.max_offset_s <= 1.0, "clock.max_offset_s must be in (0, 1] s");
}

Params load_params(const config::ParamFile& file) {
  try {
    Section root = file.root();
    Params p;
    {
      Section v = root.section("vehicle");
      p.mass_kg = v.positive("mass_kg");
      p.gravity_mps2 = v.positive("gravity_mps2");
      v.finish();
    }
    {
      Section g = root.section("position_gains");
      p.gains.kp_pos_1ps2 = g.vec3_nonneg("kp_pos_1ps2");
      p.gains.kd_pos_1ps = g.vec3_nonneg("kd_pos_1ps");
      g.finish();
    }
    {
      Section b = root.section("bhc");
      p.bhc.sphere_radius_m = b.positive("sphere_radius_m");
      p.bhc.max_rate_radps = b.positive("max_rate_radps");
      p.bhc.max_speed_mps = b.positive("max_speed_mps");
      p.bhc.rest_length_m = b.positive("rest_length_m");
      p.bhc.min_length_m = b.positive("min_length_m");
      p.bhc.descend_thrust_n = b.nonneg("descend_thrust_n");
      p.bhc.reengage = b.choice("reengage", {"rebound", "touchdown"}) == "touchdown" ? control::Reengage::kTouchdown
                                                                                    : control::Reengage::kRebound;
      b.finish();
    }
    {
      Section h = root.section("heading");
      p.heading.yaw_gain_1ps = h.nonneg("yaw_gain_1ps");
      p.heading.max_yaw_rate_radps = h.positive("max_yaw_rate_radps");
      h.finish();
    }
    {
      Section l = root.section("limits");
      p.limits.max_tilt_rad = l.positive("max_tilt_rad");
      p.limits.min_thrust_n = l.nonneg("min_thrust_n");
      p.limits.max_thrust_n = l.positive("max_thrust_n");
      p.limits.goal_min_m = l.vec3("goal_min_m");
      p.limits.goal_max_m = l.vec3("goal_max_m");
      l.finish();
    }
    {
      Section l = root.section("land");
      p.land.speed_mps = l.in_range("speed_mps", 0.01, 2.0);
      p.land.landed_height_m = l.in_range("landed_height_m", 1e-3, 0.5);
      p.land.foot_loaded_height_m = l.in_range("foot_loaded_height_m", 1e-3, 0.5);
      p.land.touch_height_m = l.in_range("touch_height_m", 1e-3, 1.0);
      p.land.touch_speed_mps = l.in_range("touch_speed_mps", 0.005, 2.0);
      p.land.approach_height_m = l.in_range("approach_height_m", 0.01, 1.0);
      p.land.approach_settle_s = l.in_range("approach_settle_s", 0.1, 30.0);
      p.land.stand_tolerance_m = l.in_range("stand_tolerance_m", 1e-3, 0.1);
      p.land.miss_below_m = l.in_range("miss_below_m", 1e-3, 0.5);
      p.land.held_s = l.in_range("held_s", 0.02, 5.0);
      l.finish();
    }
    for (Section st : root.sections_or_none("stands")) {
      Stand stand;
      stand.vehicle_id = static_cast<std::uint16_t>(st.integer_in_range("vehicle_id", 0, 65535));
      stand.position_m = st.vec3("position_m");
      st.finish();
      p.stands.push_back(stand);
    }
    {
      Section s = root.section("safety");
      p.safety.max_state_age_s = s.in_range("max_state_age_s", 1e-3, 1.0);
      p.safety.safe_thrust_n = s.nonneg("safe_thrust_n");
      p.safety.touchdown_delay_s = s.in_range("touchdown_delay_s", 0.0, 0.1);
      p.safety.safe_level_s = s.in_range("safe_level_s", 0.0, 10.0);
      p.safety.impact_g = s.in_range("impact_g", 1.0, 16.0);
      p.safety.felt_wait_s = s.in_range("felt_wait_s", 0.0, 3.0);
      p.safety.estop_hold_s = s.in_range("estop_hold_s", 0.0, 60.0);
      s.finish();
    }
    {
      Section b = root.section("battery");
      p.battery.enabled = b.boolean("enabled");
      p.battery.require_telemetry = b.boolean("require_telemetry");
      p.battery.max_age_s = b.in_range("max_age_s", 1e-3, 10.0);
      p.battery.filter_s = b.in_range("filter_s", 1e-3, 30.0);
      p.battery.takeoff_min_v = b.in_range("takeoff_min_v", 2.5, 4.35);
      p.battery.land_below_v = b.in_range("land_below_v", 2.5, 4.35);
      p.battery.stop_below_v = b.in_range("stop_below_v", 2.5, 4.35);
      b.finish();
    }
    {
      Section t = root.section("takeoff");
      p.takeoff.max_tilt_rad = t.in_range("max_tilt_rad", 0.1, 1.5);
      p.takeoff.max_age_s = t.in_range("max_age_s", 1e-3, 10.0);
      p.takeoff.liftoff_within_s = t.in_range("liftoff_within_s", 0.5, 30.0);
      p.takeoff.liftoff_rise_m = t.in_range("liftoff_rise_m", 0.001, 0.5);
      t.finish();
    }
    {
      Section c = root.section("clock");
      p.clock.require_offset = c.boolean("require_offset");
      p.clock.max_offset_s = c.in_range("max_offset_s", 1e-4, 1.0);
      c.finish();
    }
    {
      Section v = root.section("vehicles");
      p.vehicle_ids.clear();
      for (int id : v.distinct_integers_in_range("ids", 0, 65535)) p.vehicle_ids.push_back(static_cast<std::uint16_t>(id));
      v.finish();
    }
    {
      Section g = root.section("goal_store");
      p.goal_store.path = g.word("path");
      p.goal_store.resume_within_s = g.in_range("resume_within_s", 0.0, 3600.0);
      g.finish();
    }
    root.finish();
    p.validate();
    return p;
  } catch (const std::invalid_argument& e) {
    throw config::ParamError(file.name() + ": " + e.what());
  }
}

std::optional<Eigen::Vector3d> stand_of(const Params& p, std::uint16_t vehicle) {
  for (const Stand& s : p.stands) {
    if (s.vehicle_id == vehicle) return s.position_m;
  }
  return std::nullopt;
}

}  // namespace pogo::controller
