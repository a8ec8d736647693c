#include "pogo/identify/result_files.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

namespace pogo::identify {
namespace {

std::string number(double v) {
  std::ostringstream o;
  o.precision(6);
  o << v;
  return o.str();
}

// The file's own key: the drag is a vector of which the fit tells the z entry.
std::string json_key(Quantity q) {
  return q == Quantity::kDragZ ? std::string(info(q).key) + "[z]" : std::string(info(q).key);
}

}  // namespace

std::string identified_yaml(const sim::QuadStudy& assumed, const Identification& id, const std::string& assumed_name) {
  sim::QuadStudy out = assumed;
  std::map<std::string, std::string> comments;
  for (std::size_t i = 0; i < kQuantities; ++i) {
    const auto q = static_cast<Quantity>(i);
    const Estimate& e = id.fit.estimates[i];
    std::string& c = comments[info(q).key];
    if (e.identifiable) {
      VerticalParams p = VerticalParams::of(out.vehicle);
      set(p, q, e.value);
      out.vehicle.thrust_scale = p.thrust_scale;
      out.vehicle.motor_time_constant_s = p.motor_time_constant_s;
      out.vehicle.rotor_drag_kgprad.z() = std::max(p.drag_z_kgprad, 0.0);  // the file's drag is >= 0
      out.vehicle.pogo = p.pogo;
      c = "identified: " + number(e.value) + " +- " + number(e.half_width_95) + " (95 %)" +
          (q == Quantity::kDragZ ? " for z; x and y kept from " + assumed_name : "");
    } else {
      c = "kept from " + assumed_name + ": " + e.reason;
    }
  }
  out.bhc.rest_length_m = out.vehicle.pogo.rest_length_m;
  out.bhc.min_length_m = out.vehicle.pogo.min_length_m;
  for (const Statement& s : id.not_identified) {
    const std::string key = s.key.substr(0, s.key.find('['));
    if (comments.find(key) == comments.end()) comments[key] = "kept from " + assumed_name + ": " + s.text;
  }
  std::string head = "# Identified by pogo identify from " + std::to_string(id.flights.size()) + " flight(s):";
  for (const FlightAccount& f : id.flights) head += " " + f.name;
  head += "\n# Every key not identified keeps the value of " + assumed_name + ".\n";
  return head + sim::write_quad_study(out, comments);
}

std::string identified_json(const Identification& id, const std::string& assumed_name) {
  nlohmann::ordered_json j;
  j["assumed"] = assumed_name;
  j["telemetry"] = id.telemetry;
  nlohmann::ordered_json quantities = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < kQuantities; ++i) {
    const auto q = static_cast<Quantity>(i);
    const Estimate& e = id.fit.estimates[i];
    nlohmann::ordered_json x;
    x["value"] = e.value;
    x["unit"] = info(q).unit;
    x["identifiable"] = e.identifiable;
    if (e.identifiable) {
      x["interval_95"] = {e.value - e.half_width_95, e.value + e.half_width_95};
    } else {
      x["interval_95"] = nullptr;
      x["reason"] = e.reason;
    }
    quantities[json_key(q)] = x;
  }
  for (const Statement& s : id.not_identified) {
    quantities[s.key] = {{"value", nullptr}, {"identifiable", false}, {"interval_95", nullptr}, {"reason", s.text}};
  }
  j["quantities"] = quantities;
  if (id.lag_with_link_s) j["lag_with_link_s"] = *id.lag_with_link_s;
  j["fit"] = {{"rms_m", id.fit.rms_m},         {"residuals", id.fit.residuals},   {"pieces", id.fit.windows},
              {"bounce_pieces", id.fit.bounce_windows}, {"hard_stops", id.fit.hard_stops}, {"iterations", id.fit.iterations}};
  nlohmann::ordered_json flights = nlohmann::ordered_json::array();
  for (const FlightAccount& f : id.flights) {
    nlohmann::ordered_json x{{"name", f.name},       {"poses", f.poses},     {"commands", f.commands},
                             {"telemetry", f.telemetry}, {"pieces", f.windows}, {"bounces", f.bounces},
                             {"exposure_from_mocap", f.exposure_from_source}};
    x["link_delay_s"] = f.link_delay ? nlohmann::ordered_json(f.link_delay->delay_s) : nlohmann::ordered_json(nullptr);
    flights.push_back(x);
  }
  j["flights"] = flights;
  nlohmann::ordered_json bounces = nlohmann::ordered_json::array();
  for (const BounceAccount& b : id.bounces) {
    bounces.push_back({{"flight", id.flights[b.flight].name},
                       {"contact_t_s", b.contact_t_s},
                       {"apex_before_m", b.apex_before_m},
                       {"apex_after_measured_m", b.apex_after_measured_m},
                       {"apex_after_simulated_m", b.apex_after_simulated_m},
                       {"lowest_measured_m", b.lowest_measured_m},
                       {"lowest_simulated_m", b.lowest_simulated_m},
                       {"hard_stop", b.hard_stop},
                       {"rms_m", b.rms_m}});
  }
  j["bounces"] = bounces;
  return j.dump(2) + "\n";
}

std::string summary_lines(const Identification& id) {
  std::ostringstream o;
  for (std::size_t i = 0; i < kQuantities; ++i) {
    const auto q = static_cast<Quantity>(i);
    const Estimate& e = id.fit.estimates[i];
    o << "  " << json_key(q) << ": ";
    if (e.identifiable) {
      o << number(e.value) << " +- " << number(e.half_width_95) << " " << info(q).unit << " (95 %)\n";
    } else {
      o << "not identifiable (" << e.reason << "); kept " << number(e.value) << "\n";
    }
  }
  if (id.lag_with_link_s) o << "  motors' lag and link delay together: " << number(*id.lag_with_link_s) << " s\n";
  return o.str();
}

}  // namespace pogo::identify
