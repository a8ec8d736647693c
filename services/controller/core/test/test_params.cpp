#include <gtest/gtest.h>

#include <string>

#include "controller_test_support.hpp"
#include "pogo/sim/study_params.hpp"

namespace pogo::controller {
namespace {

std::string shipped_text() {
  return R"(
vehicle: {mass_kg: 0.033, gravity_mps2: 9.81}
position_gains: {kp_pos_1ps2: [7, 7, 7], kd_pos_1ps: [4, 4, 4]}
bhc: {sphere_radius_m: 0.1, max_rate_radps: 0.5, max_speed_mps: 0.1, rest_length_m: 0.01788,
      min_length_m: 0.004, descend_thrust_n: 0.0326, reengage: rebound}
heading: {yaw_gain_1ps: 2.0, max_yaw_rate_radps: 1.5}
limits: {max_tilt_rad: 0.35, min_thrust_n: 0.0, max_thrust_n: 0.48, goal_min_m: [-3, -3, 0.05],
         goal_max_m: [3, 3, 2.5]}
land: {speed_mps: 0.2, landed_height_m: 0.03, foot_loaded_height_m: 0.0175, touch_height_m: 0.06, touch_speed_mps: 0.05,
       approach_height_m: 0.1, approach_settle_s: 3.0, stand_tolerance_m: 0.01, held_s: 0.2,
       miss_below_m: 0.03}
stands: [{vehicle_id: 2, position_m: [0.5, 0.0, 0.1]}]
safety: {max_state_age_s: 0.05, safe_thrust_n: 0.29, touchdown_delay_s: 0.01, safe_level_s: 3.0, estop_hold_s: 2.0,
         impact_g: 2.0, felt_wait_s: 1.0}
vehicles: {ids: [1, 2]}
goal_store: {path: auto, resume_within_s: 10}
battery: {enabled: true, require_telemetry: true, max_age_s: 1.0, filter_s: 1.0, takeoff_min_v: 3.8, land_below_v: 3.3,
          stop_below_v: 3.1}
takeoff: {max_tilt_rad: 1.05, max_age_s: 0.3, liftoff_within_s: 3.0, liftoff_rise_m: 0.03}
clock: {require_offset: true, max_offset_s: 0.02}
)";
}

std::string load_error(const std::string& override_assignment) {
  auto file = config::ParamFile::from_string(shipped_text(), "controller.yaml");
  if (!override_assignment.empty()) file.set(override_assignment);
  try {
    (void)load_params(file);
  } catch (const config::ParamError& e) {
    return e.what();
  }
  return "";
}

TEST(FlightControlParams, ShippedFileMatchesTheVehicleParameterSet) {
  const Params p = test::shipped();
  const sim::QuadStudy study =
      sim::load_quad_study(config::ParamFile::load(sim::params_dir() / "crazyflie21_pogo.yaml"));
  EXPECT_EQ(p.mass_kg, study.vehicle.mass_kg);
  EXPECT_EQ(p.gravity_mps2, study.vehicle.gravity_mps2);
  EXPECT_EQ(p.gains.kp_pos_1ps2, study.gains.kp_pos_1ps2);
  EXPECT_EQ(p.gains.kd_pos_1ps, study.gains.kd_pos_1ps);
  EXPECT_EQ(p.bhc.sphere_radius_m, study.bhc.sphere_radius_m);
  EXPECT_EQ(p.bhc.max_rate_radps, study.bhc.max_rate_radps);
  EXPECT_EQ(p.bhc.max_speed_mps, study.bhc.max_speed_mps);
  EXPECT_EQ(p.bhc.rest_length_m, study.bhc.rest_length_m);
  EXPECT_EQ(p.bhc.min_length_m, study.bhc.min_length_m);
  EXPECT_EQ(p.bhc.descend_thrust_n, study.bhc.descend_thrust_n);
  EXPECT_DOUBLE_EQ(p.limits.max_thrust_n, 4 * study.vehicle.rotor_force_max_n);
  EXPECT_EQ(load_error(""), "");
}

TEST(FlightControlParams, ErrorsNameTheFileAndTheKey) {
  EXPECT_EQ(load_error("land.speed_mps=-1"), "controller.yaml: key 'land.speed_mps': must be in [0.01, 2], got -1");
  EXPECT_NE(load_error("land.touch_speed_mps=0.3").find("controller.yaml: land.touch_speed_mps must be positive and at most land.speed_mps"),
            std::string::npos);
  EXPECT_NE(load_error("land.foot_loaded_height_m=0.04").find("land.foot_loaded_height_m must be positive and at most"),
            std::string::npos);
  EXPECT_NE(load_error("stands=[{vehicle_id: 3, position_m: [0, 0, 0.1]}]").find("stands[0].vehicle_id 3 is not in vehicles.ids"),
            std::string::npos);
  EXPECT_NE(load_error("stands=[{vehicle_id: 2, position_m: [0, 0, 0.1]}, {vehicle_id: 2, position_m: [1, 0, 0.1]}]")
                .find("stands[1].vehicle_id: vehicle 2 has two stands"),
            std::string::npos);
  EXPECT_NE(load_error("stands=[{vehicle_id: 2, position_m: [0, 0.1]}]").find("key 'stands[0].position_m'"), std::string::npos);
  EXPECT_NE(load_error("stands=[{vehicle_id: 2}]").find("key 'stands[0].position_m': missing"), std::string::npos);
  EXPECT_EQ(load_error("stands=[]"), "");
  EXPECT_NE(load_error("clock.max_offset_s=2").find("key 'clock.max_offset_s'"), std::string::npos);
  EXPECT_NE(load_error("bhc.reengage=sideways").find("key 'bhc.reengage': must be one of rebound, touchdown"),
            std::string::npos);
  EXPECT_NE(load_error("limits.max_thrust_n=0.2").find("controller.yaml: limits.max_thrust_n must exceed the weight"),
            std::string::npos);
  EXPECT_NE(load_error("safety.safe_thrust_n=0.6").find("safety.safe_thrust_n must be inside the thrust limits"),
            std::string::npos);
  EXPECT_NE(load_error("limits.max_tilt_rad=2").find("limits.max_tilt_rad must be in (0, pi/2)"), std::string::npos);
  EXPECT_NE(load_error("limits.goal_min_m=[0, 0, 3]").find("goal_min_m must be below"), std::string::npos);
  EXPECT_NE(load_error("position_gains.kd_pos_1ps=[4, -1, 4]")
                .find("key 'position_gains.kd_pos_1ps': every element must not be negative"),
            std::string::npos)
      << load_error("position_gains.kd_pos_1ps=[4, -1, 4]");
  EXPECT_EQ(load_error("position_gains.kd_pos_1ps=[0, 0, 0]"), "");  // zero gains are allowed
  EXPECT_EQ(load_error("safety.max_state_age_s=1e6"),
            "controller.yaml: key 'safety.max_state_age_s': must be in [0.001, 1], got 1e+06");
  EXPECT_NE(load_error("safety.safe_thrust_n=0.33").find("safety.safe_thrust_n must be below the weight"), std::string::npos);
  EXPECT_NE(load_error("safety.touchdown_delay_s=1").find("key 'safety.touchdown_delay_s'"), std::string::npos);
  EXPECT_NE(load_error("safety.safe_level_s=100").find("key 'safety.safe_level_s'"), std::string::npos);
  EXPECT_NE(load_error("safety.estop_hold_s=1000").find("key 'safety.estop_hold_s'"), std::string::npos);
  EXPECT_NE(load_error("safety.impact_g=0.5").find("key 'safety.impact_g'"), std::string::npos);
  EXPECT_NE(load_error("safety.impact_g=1").find("safety.impact_g must be in (1, 16] g"), std::string::npos);  // 1 g: at rest
  EXPECT_NE(load_error("safety.felt_wait_s=5").find("key 'safety.felt_wait_s'"), std::string::npos);
  EXPECT_NE(load_error("vehicles.ids=[]").find("key 'vehicles.ids': must be a non-empty list"), std::string::npos);
  EXPECT_NE(load_error("vehicles.ids=[1, 1]").find("got 1 twice"), std::string::npos);
  EXPECT_NE(load_error("vehicles.ids=[70000]").find("key 'vehicles.ids'"), std::string::npos);
  EXPECT_EQ(load_error("battery.land_below_v=3.9"),
            "controller.yaml: battery: need takeoff_min_v > land_below_v > stop_below_v (the sag under load lies between the "
            "first two)");
  EXPECT_NE(load_error("battery.filter_s=0").find("key 'battery.filter_s'"), std::string::npos);
  EXPECT_NE(load_error("goal_store.resume_within_s=-1").find("key 'goal_store.resume_within_s'"), std::string::npos);
}

TEST(FlightControlParams, UnknownAndMissingKeysAreErrors) {
  auto extra = config::ParamFile::from_string(shipped_text() + "typo: 1\n", "controller.yaml");
  EXPECT_THROW((void)load_params(extra), config::ParamError);
  auto missing = config::ParamFile::from_string("vehicle: {mass_kg: 0.033, gravity_mps2: 9.81}\n", "c.yaml");
  try {
    (void)load_params(missing);
    FAIL() << "a file without position_gains loaded";
  } catch (const config::ParamError& e) {
    EXPECT_EQ(std::string(e.what()), "c.yaml: key 'position_gains': missing");
  }
}

TEST(FlightControlParams, ConstructorValidates) {
  Params p = test::shipped();
  p.safety.max_state_age_s = 0.0;
  EXPECT_THROW(FlightController(p, test::kVehicle), std::invalid_argument);
  p = test::shipped();
  p.gains.kd_pos_1ps.x() = std::nan("");
  EXPECT_THROW(FlightController(p, test::kVehicle), std::invalid_argument);
}

}  // namespace
}  // namespace pogo::controller
