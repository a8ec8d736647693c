#include <gtest/gtest.h>

#include <string>

#include "radio_bridge_test_support.hpp"

namespace pogo::radio_bridge {
namespace {

const char* kText = R"(
thrust_curve: {grams_per_pwm2: 1.71479058e-9, grams_per_pwm: 8.80284482e-5, offset_g: -0.221152097}
thrust_floor: {thrust_n: 0.0326, pwm: 10000}
limits: {max_thrust_n: 0.48, max_angle_rad: 0.6, max_yaw_rate_radps: 3.5}
command_timeout_s: 0.1
stop_period_s: 0.1
pose_rate_hz: 100.0
pose_broadcast: false
owner_release_s: 0.5
startup_grace_s: 0.4
stale_descent: {thrust_n: 0.29, landed_height_m: 0.03, rebound_below_m: 0.1, pose_timeout_s: 0.1, max_s: 2.0, impact_g: 2.0}
telemetry: {enabled: true, toc_cache_dir: ~/toc, motors_period_ms: 10, power_period_ms: 100, request_timeout_s: 0.2,
            max_retries: 10, params: {powerDist.idleThrust: 1000, pm.lowVoltage: 3.3}, read_params: [pm.criticalLowVoltage],
            require: [pm.vbat]}
)";

std::string load_error(const std::string& assignment) {
  auto file = config::ParamFile::from_string(kText, "radio_bridge.yaml");
  if (!assignment.empty()) file.set(assignment);
  try {
    (void)load_params(file);
  } catch (const config::ParamError& e) {
    return e.what();
  }
  return "";
}

TEST(RadioBridgeParams, ShippedFileLoads) {
  const Params p = test::shipped();
  EXPECT_EQ(p.curve.grams_per_pwm2, 1.71479058e-9);
  EXPECT_EQ(p.curve.grams_per_pwm, 8.80284482e-5);
  EXPECT_EQ(p.curve.offset_g, -0.221152097);
  EXPECT_EQ(p.floor.thrust_n, 0.0326);
  EXPECT_EQ(p.floor.pwm, 10000.0);
  EXPECT_EQ(p.command_timeout_s, 0.1);
  EXPECT_EQ(load_error(""), "");
  EXPECT_TRUE(p.telemetry.enabled);
  EXPECT_EQ(p.telemetry.motors_period_ms, 10);
}

TEST(RadioBridgeParams, TelemetryParamsAreReadInOrderAndChecked) {
  const Params p = load_params(config::ParamFile::from_string(kText, "radio_bridge.yaml"));
  ASSERT_EQ(p.telemetry.params.size(), 2u);
  EXPECT_EQ(p.telemetry.params[0].first, "powerDist.idleThrust");
  EXPECT_EQ(p.telemetry.params[1].second, 3.3);
  EXPECT_EQ(p.telemetry.toc_cache_dir.rfind("~", 0), std::string::npos) << "~ is the home folder";
  EXPECT_EQ(p.telemetry.read_params, std::vector<std::string>{"pm.criticalLowVoltage"});
  EXPECT_EQ(p.telemetry.require, std::vector<std::string>{"pm.vbat"});
  EXPECT_EQ(p.stop_period_s, 0.1);
  EXPECT_NE(load_error("stop_period_s=0.3").find("key 'stop_period_s'"), std::string::npos) << "one lost stop inside the 0.5 s level-out";
  EXPECT_NE(load_error("telemetry.request_timeout_s=0.01").find("key 'telemetry.request_timeout_s'"), std::string::npos);
  EXPECT_NE(load_error("telemetry.require=[vbat]").find("'vbat' is not group.name"), std::string::npos);
  EXPECT_NE(load_error("telemetry.motors_period_ms=20").find("key 'telemetry.motors_period_ms'"), std::string::npos);
  std::string bad = kText;
  bad.replace(bad.find("pm.lowVoltage: 3.3"), 18, "pm.lowVoltage: three");
  try {
    (void)load_params(config::ParamFile::from_string(bad, "radio_bridge.yaml"));
    FAIL() << "loaded";
  } catch (const config::ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("telemetry.params.pm.lowVoltage': must be a finite number, got 'three'"), std::string::npos)
        << e.what();
  }
}

TEST(RadioBridgeParams, ErrorsNameTheFileAndTheKey) {
  EXPECT_NE(load_error("stale_descent.impact_g=0.5").find("key 'stale_descent.impact_g'"), std::string::npos);
  EXPECT_NE(load_error("stale_descent.impact_g=1").find("stale_descent.impact_g must be in (1, 16] g"), std::string::npos);
  EXPECT_EQ(load_error("thrust_floor.pwm=500"),
            "radio_bridge.yaml: key 'thrust_floor.pwm': must be in [1000, 60000], got 500");
  EXPECT_EQ(load_error("thrust_floor.pwm=10000.5"),
            "radio_bridge.yaml: key 'thrust_floor.pwm': must be a whole number, got 10000.5");
  EXPECT_EQ(load_error("pose_rate_hz=0"), "radio_bridge.yaml: key 'pose_rate_hz': must be positive, got 0");
  EXPECT_NE(load_error("thrust_curve.grams_per_pwm=-1").find("radio_bridge.yaml: thrust_curve: the force must rise"),
            std::string::npos);
  EXPECT_NE(load_error("command_timeout_s=5").find("command_timeout_s must be in (0, 2]"), std::string::npos);
  auto extra = config::ParamFile::from_string(std::string(kText) + "extra: 1\n", "radio_bridge.yaml");
  EXPECT_THROW((void)load_params(extra), config::ParamError);
}

TEST(RadioBridgeParams, ConstructorValidates) {
  Params p = test::shipped();
  p.max_angle_rad = 2.0;
  EXPECT_THROW(RadioBridge(p, test::kVehicle), std::invalid_argument);
}

}  // namespace
}  // namespace pogo::radio_bridge
