#include "pogo/estimator/params.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

namespace pogo::estimator {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One table of rules serves both validate() and the loader, so the two can never disagree.
struct RealField {
  const char* key;
  double EstimatorParams::*member;
  bool zero_allowed;
  double max;
};

constexpr RealField kReals[] = {
    {"position_sigma_m", &EstimatorParams::position_sigma_m, false, kInf},
    {"attitude_sigma_rad", &EstimatorParams::attitude_sigma_rad, false, kInf},
    {"jerk_density_m2ps5", &EstimatorParams::jerk_density_m2ps5, true, kInf},
    {"angular_accel_density_rad2ps3", &EstimatorParams::angular_accel_density_rad2ps3, true, kInf},
    {"impact_velocity_sigma_mps", &EstimatorParams::impact_velocity_sigma_mps, true, kInf},
    {"impact_rate_sigma_radps", &EstimatorParams::impact_rate_sigma_radps, true, kInf},
    {"impact_max_height_m", &EstimatorParams::impact_max_height_m, false, kInf},
    {"initial_velocity_sigma_mps", &EstimatorParams::initial_velocity_sigma_mps, false, kInf},
    {"initial_accel_sigma_mps2", &EstimatorParams::initial_accel_sigma_mps2, false, kInf},
    {"initial_rate_sigma_radps", &EstimatorParams::initial_rate_sigma_radps, false, kInf},
    {"gate_nis", &EstimatorParams::gate_nis, false, kInf},
    // Seconds, not minutes: a longer prediction is meaningless and this keeps the ns arithmetic small.
    {"predict_for_s", &EstimatorParams::predict_for_s, true, 10.0},
    {"pose_timeout_s", &EstimatorParams::pose_timeout_s, false, 10.0},
    // Below 1 so that an accepted quaternion can always be normalized.
    {"quaternion_norm_tolerance", &EstimatorParams::quaternion_norm_tolerance, false, 0.5},
};

struct IntField {
  const char* key;
  int EstimatorParams::*member;
  int lo;
  int hi;
};

constexpr IntField kInts[] = {
    {"reinit_after_rejections", &EstimatorParams::reinit_after_rejections, 1, 1000},
};

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::optional<std::string> real_error(const RealField& f, double v) {
  if (!std::isfinite(v)) return "must be finite, got " + number(v);
  if (f.zero_allowed && v < 0.0) return "must not be negative, got " + number(v);
  if (!f.zero_allowed && v <= 0.0) return "must be positive, got " + number(v);
  if (v > f.max) return "must be at most " + number(f.max) + ", got " + number(v);
  return std::nullopt;
}

std::optional<std::string> int_error(const IntField& f, int v) {
  if (v < f.lo || v > f.hi) {
    return "must be in [" + std::to_string(f.lo) + ", " + std::to_string(f.hi) + "], got " + std::to_string(v);
  }
  return std::nullopt;
}

}  // namespace

void EstimatorParams::validate() const {
  const auto fail = [](const char* key, const std::string& what) {
    throw std::invalid_argument(std::string("estimator parameter '") + key + "': " + what);
  };
  for (const auto& f : kReals) {
    if (auto e = real_error(f, this->*f.member)) fail(f.key, *e);
  }
  for (const auto& f : kInts) {
    if (auto e = int_error(f, this->*f.member)) fail(f.key, *e);
  }
  // Not a key of the file: the service sets it from the instances its DDS profile holds (the fleet's bound).
  if (max_vehicles < 1 || max_vehicles > 65536) fail("max_vehicles", "must be in [1, 65536], got " + std::to_string(max_vehicles));
}

EstimatorParams load_estimator_params(config::Section section) {
  EstimatorParams p;
  for (const auto& f : kReals) {
    p.*f.member = section.finite(f.key);
    if (auto e = real_error(f, p.*f.member)) section.fail(f.key, *e);
  }
  for (const auto& f : kInts) {
    p.*f.member = section.integer_in_range(f.key, f.lo, f.hi);
  }
  section.finish();
  p.validate();
  return p;
}

}  // namespace pogo::estimator
