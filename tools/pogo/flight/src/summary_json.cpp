#include "pogo/flight/summary_json.hpp"

#include "pogo/report/landing_json.hpp"

namespace pogo::flight {
namespace {

nlohmann::ordered_json optional(const std::optional<double>& v) { return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(); }

}  // namespace

nlohmann::ordered_json summary_json(const report::FlightSummary& s) {
  const report::EnergyComparison& e = s.energy;
  nlohmann::ordered_json j;
  j["energy_source"] = s.emulated ? "truth" : "telemetry";
  j["bounces"] = s.bounces;
  j["bounce_time_s"] = e.bounce_time_s;
  j["energy_sum_bounce_ns"] = e.bounce_sum_ns;
  j["energy_sum_hover_same_time_ns"] = e.hover_same_time_sum_ns();
  j["energy_norm_bounce_ns"] = e.bounce_norm_ns;
  j["energy_norm_hover_same_time_ns"] = e.hover_same_time_norm_ns();
  j["saving_sum"] = e.saving_sum();
  j["saving_norm"] = e.saving_norm();
  j["energy_j_bounce"] = e.bounce_j;
  j["energy_j_hover_same_time"] = e.hover_same_time_j();
  j["saving_j"] = e.saving_j();
  j["hover_power_w"] = e.hover_power_w;
  j["telemetry_vs_truth_j"] = optional(s.telemetry_vs_truth_j);
  j["touchdowns"] = s.touchdowns;
  j["hard_stops"] = s.hard_stops;
  j["hover_rms_error_m"] = s.hover_rms_error_m;
  j["latency_samples"] = s.latency.samples;
  j["latency_p50_us"] = s.latency.p50_us;
  j["latency_p99_us"] = s.latency.p99_us;
  j["latency_max_us"] = s.latency.max_us;
  j["battery_rest_v"] = optional(s.battery_rest_v);
  j["battery_min_loaded_v"] = optional(s.battery_min_loaded_v);
  j["battery_end_v"] = optional(s.battery_end_v);
  j["landing"] = report::landing_json(s.landing);
  return j;
}

}  // namespace pogo::flight
