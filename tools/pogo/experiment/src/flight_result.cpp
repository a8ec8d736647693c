#include "pogo/experiment/flight_result.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "pogo/report/landing_json.hpp"
#include <sstream>
#include <stdexcept>

namespace pogo::experiment {
namespace {

using nlohmann::json;

json optional(const std::optional<double>& v) { return v ? json(*v) : json(); }
std::optional<double> optional_of(const json& j) { return j.is_null() ? std::nullopt : std::optional<double>(j.get<double>()); }

}  // namespace

std::string FlightId::name() const {
  char b[48];
  std::snprintf(b, sizeof(b), "h%.2f_r%d", height_m, repeat);
  return b;
}

std::vector<FlightId> plan(const std::vector<double>& heights_m, int repeats) {
  std::vector<FlightId> out;
  for (const double h : heights_m) {
    for (int r = 1; r <= repeats; ++r) out.push_back({h, r});
  }
  return out;
}

PowerTrace::PowerTrace(double start_s, double bin_s) : start_s_(start_s), bin_s_(bin_s) {
  if (!(bin_s > 0.0)) throw std::invalid_argument("PowerTrace: bin_s must be positive");
}

void PowerTrace::add(double t_s, double energy_j) {
  if (last_ && t_s <= last_->first) return;
  // Every bin boundary crossed since the last reading gets the meter there, interpolated.
  while (true) {
    const double edge = start_s_ + bin_s_ * static_cast<double>(bin_start_j_.size());
    if (edge > t_s) break;
    if (!last_) {
      if (edge < t_s - bin_s_) {  // the first reading came after this edge: start at the reading's bin
        start_s_ += bin_s_ * std::floor((t_s - start_s_) / bin_s_);
        continue;
      }
      bin_start_j_.push_back(energy_j);
      continue;
    }
    const auto [t0, e0] = *last_;
    bin_start_j_.push_back(e0 + (energy_j - e0) * (edge - t0) / (t_s - t0));
  }
  last_ = {t_s, energy_j};
}

std::vector<double> PowerTrace::watts() const {
  std::vector<double> out;
  for (std::size_t i = 1; i < bin_start_j_.size(); ++i) out.push_back((bin_start_j_[i] - bin_start_j_[i - 1]) / bin_s_);
  return out;
}

std::filesystem::path result_path(const std::filesystem::path& dir, const FlightId& id) {
  return dir / "flights" / (id.name() + ".json");
}

void save(const std::filesystem::path& dir, const FlightResult& r) {
  json j;
  j["height_m"] = r.id.height_m;
  j["repeat"] = r.id.repeat;
  j["energy_source"] = r.energy_source;
  j["window_s"] = r.window_s;
  j["hover_j"] = r.hover_j;
  j["bounce_j"] = r.bounce_j;
  j["hover_sum_ns"] = r.hover_sum_ns;
  j["bounce_sum_ns"] = r.bounce_sum_ns;
  j["saving_j"] = r.saving_j();
  j["saving_sum"] = r.saving_sum();
  j["bounces"] = r.bounces;
  j["touchdowns"] = r.touchdowns;
  j["hard_stops"] = r.hard_stops;
  j["hover_rms_error_m"] = r.hover_rms_error_m;
  j["battery_start_v"] = optional(r.battery_start_v);
  j["battery_min_loaded_v"] = optional(r.battery_min_loaded_v);
  j["recording"] = r.recording;
  j["landing"] = report::landing_json(r.landing);
  j["power_bin_s"] = r.power_bin_s;
  j["hover_power_w"] = r.hover_power_w;
  j["bounce_power_w"] = r.bounce_power_w;
  const auto path = result_path(dir, r.id);
  std::filesystem::create_directories(path.parent_path());
  const auto tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << j.dump(1) << "\n";
    out.close();
    if (!out) throw std::runtime_error("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

std::optional<FlightResult> load(const std::filesystem::path& dir, const FlightId& id) {
  const auto path = result_path(dir, id);
  if (!std::filesystem::exists(path)) return std::nullopt;
  try {
    std::ifstream in(path);
    const json j = json::parse(in);
    FlightResult r;
    r.id = {j.at("height_m").get<double>(), j.at("repeat").get<int>()};
    if (r.id.name() != id.name()) throw std::runtime_error("it holds flight " + r.id.name());
    r.energy_source = j.at("energy_source").get<std::string>();
    r.window_s = j.at("window_s").get<double>();
    r.hover_j = j.at("hover_j").get<double>();
    r.bounce_j = j.at("bounce_j").get<double>();
    r.hover_sum_ns = j.at("hover_sum_ns").get<double>();
    r.bounce_sum_ns = j.at("bounce_sum_ns").get<double>();
    r.bounces = j.at("bounces").get<int>();
    r.touchdowns = j.at("touchdowns").get<int>();
    r.hard_stops = j.at("hard_stops").get<int>();
    r.hover_rms_error_m = j.at("hover_rms_error_m").get<double>();
    r.battery_start_v = optional_of(j.at("battery_start_v"));
    r.battery_min_loaded_v = optional_of(j.at("battery_min_loaded_v"));
    r.recording = j.at("recording").get<std::string>();
    // Results written before landings were measured have no "landing": read as not measured.
    if (const auto l = j.find("landing"); l != j.end()) r.landing = report::landing_from_json(*l);
    r.power_bin_s = j.at("power_bin_s").get<double>();
    r.hover_power_w = j.at("hover_power_w").get<std::vector<double>>();
    r.bounce_power_w = j.at("bounce_power_w").get<std::vector<double>>();
    if (!(r.hover_j > 0.0) || !std::isfinite(r.bounce_j) || !(r.window_s > 0.0)) throw std::runtime_error("its energies are not usable");
    return r;
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": not a flight result (" + e.what() +
                             "); move it away to fly that flight again");
  }
}

}  // namespace pogo::experiment
