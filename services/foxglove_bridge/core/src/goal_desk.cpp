#include "pogo/foxglove_bridge/goal_desk.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "pogo/graph/goal_modes.hpp"

namespace pogo::foxglove_bridge {
namespace {

using nlohmann::json;

constexpr std::string_view kModes = "GOAL_HOVER, GOAL_BOUNCE, GOAL_LAND, GOAL_EMERGENCY_STOP (or hover, bounce, land, estop)";

std::optional<graph::GoalMode> mode_of(const json& v) {
  if (v.is_number_unsigned()) return graph::enum_from_int<graph::GoalMode>(v.get<long long>());
  if (!v.is_string()) return std::nullopt;
  const std::string s = v.get<std::string>();
  for (std::size_t i = 0; i < graph::EnumTraits<graph::GoalMode>::count; ++i) {
    const auto m = static_cast<graph::GoalMode>(i);
    std::string idl = "GOAL_" + std::string(graph::enum_label(m));
    std::transform(idl.begin(), idl.end(), idl.begin(), [](unsigned char c) { return std::toupper(c); });
    if (s == idl) return m;
  }
  return graph::goal_mode_of(s);
}

std::optional<double> finite(const json& v) {
  if (!v.is_number()) return std::nullopt;
  const double d = v.get<double>();
  return std::isfinite(d) ? std::optional(d) : std::nullopt;
}

std::variant<Eigen::Vector3d, std::string> position_of(const json& v) {
  std::array<std::optional<double>, 3> xyz;
  if (v.is_array() && v.size() == 3) {
    for (std::size_t i = 0; i < 3; ++i) xyz[i] = finite(v[i]);
  } else if (v.is_object() && v.size() == 3 && v.contains("x") && v.contains("y") && v.contains("z")) {
    xyz = {finite(v["x"]), finite(v["y"]), finite(v["z"])};
  } else {
    return std::string("position_m must be {\"x\": X, \"y\": Y, \"z\": Z} or [X, Y, Z] in m");
  }
  if (!xyz[0] || !xyz[1] || !xyz[2]) return std::string("position_m must hold three finite numbers (m)");
  return Eigen::Vector3d(*xyz[0], *xyz[1], *xyz[2]);
}

std::string outcome_words(const graph::CommandReply& r, const graph::Goal& g) {
  const std::string what = "goal " + std::string(graph::goal_mode_name(g.mode)) + " for vehicle " + std::to_string(g.vehicle_id);
  switch (r.outcome) {
    case graph::ReplyOutcome::kAccepted:
      return what + " accepted by " + r.service + (r.reason.empty() ? "" : ": " + r.reason) + (r.note.empty() ? "" : " (" + r.note + ")");
    case graph::ReplyOutcome::kRefused: return what + " refused by " + r.service + ": " + r.reason;
    case graph::ReplyOutcome::kNotYet: break;
  }
  return what + " not taken yet by " + r.service + ": " + r.reason + " (publish it again in a moment)";
}

}  // namespace

void ControlParams::validate() const {
  if (!(repeat_s >= 0.05 && repeat_s <= 10.0)) throw std::invalid_argument("repeat_s must be in [0.05, 10] s");
  if (!(answer_timeout_s >= repeat_s && answer_timeout_s <= 60.0)) throw std::invalid_argument("answer_timeout_s must be in [repeat_s, 60] s");
}

GoalDesk::GoalDesk(ControlParams params) : p_(std::move(params)) { p_.validate(); }

std::variant<graph::Goal, std::string> GoalDesk::take(std::uint64_t client, std::string_view text, std::int64_t now_ns,
                                                      std::uint64_t request_id, const std::string& via) {
  if (!p_.enabled) return std::string("goals from the view are off (control.enabled in the bridge's YAML)");
  const std::size_t mine = static_cast<std::size_t>(
      std::count_if(pending_.begin(), pending_.end(), [&](const auto& p) { return p.second.client == client; }));
  if (mine >= kMaxPending) return "already " + std::to_string(mine) + " goals waiting for the controller's answer: wait for them";
  const json j = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) return std::string("a goal is a JSON object: {\"vehicle_id\": 1, \"mode\": \"GOAL_HOVER\", \"position_m\": {\"x\": 0, \"y\": 0, \"z\": 0.3}}");
  for (const auto& [key, value] : j.items()) {
    if (key != "vehicle_id" && key != "mode" && key != "position_m" && key != "yaw_rad") {
      return "unknown field '" + key + "' (a goal has vehicle_id, mode, position_m, yaw_rad)";
    }
  }
  graph::Goal g;
  if (!j.contains("vehicle_id") || !j["vehicle_id"].is_number_unsigned() || j["vehicle_id"].get<std::uint64_t>() > 65535) {
    return std::string("vehicle_id must be a vehicle's number (0-65535)");
  }
  g.vehicle_id = static_cast<std::uint16_t>(j["vehicle_id"].get<std::uint64_t>());
  if (!p_.vehicles.empty() && std::find(p_.vehicles.begin(), p_.vehicles.end(), g.vehicle_id) == p_.vehicles.end()) {
    return "vehicle " + std::to_string(g.vehicle_id) + " is not one the view may command (control.vehicles)";
  }
  const auto mode = j.contains("mode") ? mode_of(j["mode"]) : std::nullopt;
  if (!mode) return "mode must be one of " + std::string(kModes);
  g.mode = *mode;
  if (j.contains("position_m")) {
    auto r = position_of(j["position_m"]);
    if (auto* why = std::get_if<std::string>(&r)) return *why;
    g.position_m = std::get<Eigen::Vector3d>(r);
  } else if (g.mode == graph::GoalMode::kHover || g.mode == graph::GoalMode::kBounce) {
    return "position_m is needed to " + std::string(graph::goal_mode_name(g.mode));
  }
  if (j.contains("yaw_rad")) {
    const auto yaw = finite(j["yaw_rad"]);
    if (!yaw) return std::string("yaw_rad must be a finite number (rad)");
    g.yaw_rad = *yaw;
  }
  g.stamp_ns = now_ns;
  g.request_id = request_id;
  g.requester = ("foxglove client " + std::to_string(client) + " via " + via).substr(0, 64);
  g.origin = graph::GoalOrigin::kRequested;
  pending_[request_id] = {client, g, now_ns, now_ns};
  return g;
}

std::vector<graph::Goal> GoalDesk::due(std::int64_t now_ns) {
  std::vector<graph::Goal> out;
  const auto repeat_ns = static_cast<std::int64_t>(p_.repeat_s * 1e9);
  for (auto& [id, p] : pending_) {
    if (now_ns - p.last_ns >= repeat_ns) {
      p.last_ns = now_ns;
      out.push_back(p.goal);
    }
  }
  return out;
}

std::optional<GoalOutcome> GoalDesk::on_reply(const graph::CommandReply& reply) {
  const auto it = pending_.find(reply.request_id);
  if (it == pending_.end()) return std::nullopt;
  const Pending p = it->second;
  pending_.erase(it);
  return GoalOutcome{p.client, reply.outcome == graph::ReplyOutcome::kAccepted, outcome_words(reply, p.goal)};
}

std::vector<GoalOutcome> GoalDesk::expired(std::int64_t now_ns) {
  std::vector<GoalOutcome> out;
  const auto timeout_ns = static_cast<std::int64_t>(p_.answer_timeout_s * 1e9);
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (now_ns - it->second.first_ns < timeout_ns) {
      ++it;
      continue;
    }
    out.push_back({it->second.client, false,
                   "goal " + std::string(graph::goal_mode_name(it->second.goal.mode)) + " for vehicle " +
                       std::to_string(it->second.goal.vehicle_id) + ": no controller answered in " +
                       std::to_string(static_cast<int>(p_.answer_timeout_s * 1000)) + " ms (is pogo-controller running, and does it fly this vehicle?)"});
    it = pending_.erase(it);
  }
  return out;
}

}  // namespace pogo::foxglove_bridge
