#include "pogo/report/landing_json.hpp"

namespace pogo::report {

nlohmann::ordered_json landing_json(const std::optional<LandingOutcome>& o) {
  if (!o) return nlohmann::ordered_json();
  return {{"upright", o->upright()},
          {"end_tilt_deg", o->end_tilt_deg},
          {"end_height_m", o->end_height_m},
          {"impact_speed_mps", o->impact_speed_mps},
          {"peak_tilt_rate_radps", o->peak_tilt_rate_radps}};
}

std::optional<LandingOutcome> landing_from_json(const nlohmann::json& j) {
  if (j.is_null()) return std::nullopt;
  LandingOutcome o;
  o.end_tilt_deg = j.at("end_tilt_deg").get<double>();
  o.end_height_m = j.at("end_height_m").get<double>();
  o.impact_speed_mps = j.at("impact_speed_mps").get<double>();
  o.peak_tilt_rate_radps = j.at("peak_tilt_rate_radps").get<double>();
  return o;
}

}  // namespace pogo::report
