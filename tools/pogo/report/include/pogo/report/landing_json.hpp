#pragma once
// How a landing ended (landing_meter.hpp) as JSON, one layout for pogo mission's summary and pogo experiment's flight
// files: {"upright", "end_tilt_deg", "end_height_m", "impact_speed_mps", "peak_tilt_rate_radps"}, or null when the
// vehicle did not come to rest in time.

#include <nlohmann/json.hpp>
#include <optional>

#include "pogo/report/landing_meter.hpp"

namespace pogo::report {

nlohmann::ordered_json landing_json(const std::optional<LandingOutcome>& o);
/// The outcome back from landing_json's layout; nullopt for null. Throws nlohmann's errors for a damaged object.
std::optional<LandingOutcome> landing_from_json(const nlohmann::json& j);

}  // namespace pogo::report
