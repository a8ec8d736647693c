#include "pogo/radio_bridge/params.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "pogo/crtp/commander.hpp"

namespace pogo::radio_bridge {
namespace {

using config::Section;

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(what);
}

bool positive(double v) { return std::isfinite(v) && v > 0.0; }
bool nonneg(double v) { return std::isfinite(v) && v >= 0.0; }

// "~/x" is $HOME/x, as a lab writes a cache folder.
std::string expand_home(const std::string& path) {
  if (path.rfind("~/", 0) != 0) return path;
  const char* home = std::getenv("HOME");
  return home != nullptr && *home != '\0' ? std::string(home) + path.substr(1) : path;
}

}  // namespace

void Params::validate() const {
  (void)ThrustCurve(curve);
  require(std::isfinite(floor.thrust_n) && floor.thrust_n >= 0.0, "thrust_floor.thrust_n must be non-negative and finite");
  require(floor.pwm >= crtp::kRpytMinThrust && floor.pwm <= crtp::kRpytMaxThrust && floor.pwm == std::floor(floor.pwm),
          "thrust_floor.pwm must be a whole number in 1000..60000 (below 1000 the firmware cuts the motors)");
  require(positive(max_thrust_n) && max_thrust_n > floor.thrust_n, "limits.max_thrust_n must exceed thrust_floor.thrust_n");
  require(positive(max_angle_rad) && max_angle_rad < M_PI / 2, "limits.max_angle_rad must be in (0, pi/2)");
  require(positive(max_yaw_rate_radps), "limits.max_yaw_rate_radps must be positive and finite");
  require(positive(command_timeout_s) && command_timeout_s <= 2.0,
          "command_timeout_s must be in (0, 2] (the firmware itself stops the motors after 2 s)");
  require(positive(pose_rate_hz) && pose_rate_hz <= 1000.0, "pose_rate_hz must be in (0, 1000]");
  require(positive(stop_period_s) && stop_period_s <= 0.25,
          "stop_period_s must be in (0, 0.25] s (the firmware levels a flying vehicle 0.5 s after its last setpoint: one stop "
          "lost must not make a gap that long)");
  require(positive(owner_release_s) && owner_release_s <= 10.0, "owner_release_s must be in (0, 10]");
  require(nonneg(startup_grace_s) && startup_grace_s < 2.0,
          "startup_grace_s must be in [0, 2) (the firmware stops the motors after 2 s without setpoints)");
  require(nonneg(descent.thrust_n) && descent.thrust_n < max_thrust_n, "stale_descent.thrust_n must be in [0, limits.max_thrust_n)");
  require(positive(descent.landed_height_m), "stale_descent.landed_height_m must be positive");
  require(positive(descent.rebound_below_m) && descent.rebound_below_m >= descent.landed_height_m,
          "stale_descent.rebound_below_m must be at least stale_descent.landed_height_m");
  require(positive(descent.pose_timeout_s), "stale_descent.pose_timeout_s must be positive");
  require(std::isfinite(descent.impact_g) && descent.impact_g > 1.0 && descent.impact_g <= 16.0,
          "stale_descent.impact_g must be in (1, 16] g (1 g is the reading at rest)");
  require(nonneg(descent.max_s) && descent.max_s <= 2.0,
          "stale_descent.max_s must be in [0, 2] (the firmware itself stops the motors after 2 s without setpoints)");
  telemetry.validate();
}

Params load_params(const config::ParamFile& file) {
  try {
    Section root = file.root();
    Params p;
    {
      Section c = root.section("thrust_curve");
      p.curve.grams_per_pwm2 = c.finite("grams_per_pwm2");
      p.curve.grams_per_pwm = c.finite("grams_per_pwm");
      p.curve.offset_g = c.finite("offset_g");
      c.finish();
    }
    {
      Section f = root.section("thrust_floor");
      p.floor.thrust_n = f.nonneg("thrust_n");
      p.floor.pwm = f.integer_in_range("pwm", static_cast<int>(crtp::kRpytMinThrust), static_cast<int>(crtp::kRpytMaxThrust));
      f.finish();
    }
    {
      Section l = root.section("limits");
      p.max_thrust_n = l.positive("max_thrust_n");
      p.max_angle_rad = l.positive("max_angle_rad");
      p.max_yaw_rate_radps = l.positive("max_yaw_rate_radps");
      l.finish();
    }
    p.command_timeout_s = root.positive("command_timeout_s");
    p.stop_period_s = root.in_range("stop_period_s", 0.001, 0.25);
    p.pose_rate_hz = root.positive("pose_rate_hz");
    p.pose_broadcast = root.boolean("pose_broadcast");
    p.owner_release_s = root.in_range("owner_release_s", 0.01, 10.0);
    p.startup_grace_s = root.in_range("startup_grace_s", 0.0, 1.99);
    {
      Section d = root.section("stale_descent");
      p.descent.thrust_n = d.nonneg("thrust_n");
      p.descent.landed_height_m = d.positive("landed_height_m");
      p.descent.rebound_below_m = d.positive("rebound_below_m");
      p.descent.pose_timeout_s = d.positive("pose_timeout_s");
      p.descent.max_s = d.in_range("max_s", 0.0, 2.0);
      p.descent.impact_g = d.in_range("impact_g", 1.0, 16.0);
      d.finish();
    }
    {
      Section t = root.section("telemetry");
      p.telemetry.enabled = t.boolean("enabled");
      p.telemetry.toc_cache_dir = expand_home(t.optional_word("toc_cache_dir").value_or(""));
      p.telemetry.motors_period_ms = t.integer_in_range("motors_period_ms", 1, 10);
      p.telemetry.power_period_ms = t.integer_in_range("power_period_ms", 10, 100);
      p.telemetry.request_timeout_s = t.in_range("request_timeout_s", TelemetryClient::kShortestTimeoutS, 10.0);
      p.telemetry.max_retries = t.integer_in_range("max_retries", 0, 1000);
      p.telemetry.read_params = t.words("read_params");
      p.telemetry.require = t.words("require");
      for (const auto& [name, text] : t.scalar_map("params")) {
        try {
          std::size_t used = 0;
          const double v = std::stod(text, &used);
          if (used != text.size() || !std::isfinite(v)) throw std::invalid_argument("");
          p.telemetry.params.emplace_back(name, v);
        } catch (const std::exception&) {
          t.fail("params." + name, "must be a finite number, got '" + text + "'");
        }
      }
      t.finish();
    }
    root.finish();
    p.validate();
    return p;
  } catch (const std::invalid_argument& e) {
    throw config::ParamError(file.name() + ": " + e.what());
  }
}

}  // namespace pogo::radio_bridge
