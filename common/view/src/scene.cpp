#include "pogo/view/scene.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace pogo::view {
namespace {

namespace fm = foxglove::msg;

// The Crazyflie 2.1's size, to draw it: 92 mm between diagonal motors (arm 0.046 m), 45 mm propellers.
constexpr double kArmM = 0.046;
constexpr double kPropellerM = 0.045;
constexpr double kStickDiameterM = 0.004;

constexpr std::array<std::pair<std::string_view, graph::GoalMode>, 4> kModeWords{{
    {"hover at", graph::GoalMode::kHover},
    {"bounce from", graph::GoalMode::kBounce},
    {"land", graph::GoalMode::kLand},
    {"emergency stop", graph::GoalMode::kEmergencyStop}}};

fm::Time time_of(std::int64_t ns) {
  ns = std::max<std::int64_t>(ns, 0);
  return {static_cast<std::uint32_t>(ns / 1'000'000'000), static_cast<std::uint32_t>(ns % 1'000'000'000)};
}

fm::Color rgba(double r, double g, double b, double a) { return {r, g, b, a}; }

fm::Pose at(double x, double y, double z) { return {{x, y, z}, {}}; }

fm::Pose rotated_about_z(double x, double y, double z, double yaw_rad) {
  return {{x, y, z}, {0.0, 0.0, std::sin(yaw_rad / 2.0), std::cos(yaw_rad / 2.0)}};
}

fm::Color body_color(graph::StateValidity v) {
  switch (v) {
    case graph::StateValidity::kValid: return rgba(0.20, 0.22, 0.25, 1.0);
    case graph::StateValidity::kPredicting: return rgba(0.95, 0.65, 0.10, 1.0);  // tracking lost: amber
    case graph::StateValidity::kInvalid: break;
  }
  return rgba(0.85, 0.15, 0.15, 1.0);
}

std::string_view mode_words(graph::GoalMode m) {
  for (const auto& [words, mode] : kModeWords) {
    if (mode == m) return words;
  }
  return "goal";
}

fm::SceneEntity body(const graph::VehicleState& s, const ViewParams& p) {
  fm::SceneEntity e;
  e.timestamp = time_of(s.time.stamp_ns);
  e.frame_id = vehicle_frame(s.vehicle_id);
  e.id = "vehicle/" + std::to_string(s.vehicle_id);
  e.frame_locked = true;
  e.metadata = {{"vehicle_id", std::to_string(s.vehicle_id)},
                {"validity", std::string(graph::enum_label(s.validity))}};
  const fm::Color frame_color = body_color(s.validity);
  e.cubes.push_back({at(0.0, 0.0, 0.004), {0.034, 0.034, 0.008}, frame_color});
  // Two crossed arms, motor to motor, and the four propeller disks (the "X" configuration: motors at 45 deg).
  for (const double yaw : {M_PI / 4.0, -M_PI / 4.0}) {
    e.cubes.push_back({rotated_about_z(0.0, 0.0, 0.006, yaw), {2.0 * kArmM, 0.004, 0.003}, frame_color});
  }
  for (int i = 0; i < 4; ++i) {
    const double a = M_PI / 4.0 + i * M_PI / 2.0;
    fm::CylinderPrimitive disk;
    disk.pose = at(kArmM * std::cos(a), kArmM * std::sin(a), 0.012);
    disk.size = {kPropellerM, kPropellerM, 0.002};
    disk.bottom_scale = disk.top_scale = 1.0;
    disk.color = rgba(0.55, 0.75, 0.95, 0.45);
    e.cylinders.push_back(disk);
  }
  // The stick from the centre of mass down the body's z axis, and its foot.
  const double length = stick_length_m(s, p);
  fm::CylinderPrimitive stick;
  stick.pose = at(0.0, 0.0, -length / 2.0);
  stick.size = {kStickDiameterM, kStickDiameterM, length};
  stick.bottom_scale = stick.top_scale = 1.0;
  stick.color = length < p.stick_rest_length_m ? rgba(0.95, 0.45, 0.10, 1.0) : rgba(0.60, 0.60, 0.60, 1.0);
  e.cylinders.push_back(stick);
  e.spheres.push_back({at(0.0, 0.0, -length), {0.007, 0.007, 0.007}, rgba(0.15, 0.15, 0.15, 1.0)});
  fm::TextPrimitive label;
  label.pose = at(0.0, 0.0, 0.05);
  label.billboard = true;
  label.font_size = 14.0;
  label.scale_invariant = true;
  label.color = rgba(1.0, 1.0, 1.0, 1.0);
  char text[64];
  std::snprintf(text, sizeof text, "%u  z %.3f m  stick %.1f mm", s.vehicle_id, s.position_m.z(), 1000.0 * length);
  label.text = text;
  e.texts.push_back(label);
  return e;
}

fm::SceneEntity goal_entity(const graph::VehicleState& s, const graph::Goal& g, const ViewParams& p) {
  fm::SceneEntity e;
  e.timestamp = time_of(s.time.stamp_ns);
  e.frame_id = p.world_frame;
  e.id = "goal/" + std::to_string(g.vehicle_id);
  e.frame_locked = false;
  const auto& r = g.position_m;
  e.spheres.push_back({at(r.x(), r.y(), r.z()), {0.015, 0.015, 0.015}, rgba(0.20, 0.85, 0.35, 0.9)});
  // The height the goal holds (hover) or drops from (bounce): a thin disk around the goal, and a line to the floor.
  fm::CylinderPrimitive height;
  height.pose = at(r.x(), r.y(), r.z());
  height.size = {0.2, 0.2, 0.001};
  height.bottom_scale = height.top_scale = 1.0;
  height.color = g.mode == graph::GoalMode::kBounce ? rgba(0.95, 0.55, 0.15, 0.25) : rgba(0.20, 0.85, 0.35, 0.25);
  e.cylinders.push_back(height);
  fm::LinePrimitive drop;
  drop.type = fm::LineType::kLineList;
  drop.pose = at(0.0, 0.0, 0.0);
  drop.thickness = 1.0;
  drop.scale_invariant = true;
  drop.points = {{r.x(), r.y(), r.z()}, {r.x(), r.y(), 0.0}};
  drop.color = rgba(0.20, 0.85, 0.35, 0.6);
  e.lines.push_back(drop);
  fm::TextPrimitive label;
  label.pose = at(r.x(), r.y(), r.z() + 0.03);
  label.billboard = true;
  label.font_size = 12.0;
  label.scale_invariant = true;
  label.color = rgba(0.20, 0.85, 0.35, 1.0);
  char text[64];
  std::snprintf(text, sizeof text, "%s %.2f m", std::string(mode_words(g.mode)).c_str(), r.z());
  label.text = text;
  e.texts.push_back(label);
  return e;
}

}  // namespace

std::span<const ViewChannelSource> view_channels() {
  static const std::array<ViewChannelSource, 3> kChannels{{
      {{kTransformsTopic, &fm::kFrameTransformsSchema}, "pogo/state"},
      {{kSceneTopic, &fm::kSceneUpdateSchema}, "pogo/state"},
      {{kLogTopic, &fm::kLogSchema}, "pogo/log"}}};
  return kChannels;
}

ViewMessage log_line(const graph::ServiceLog& line) {
  fm::Log log;
  log.timestamp = time_of(line.stamp_ns);
  switch (line.severity) {
    case graph::LogSeverity::kDebug: log.level = fm::LogLevel::kDebug; break;
    case graph::LogSeverity::kInfo: log.level = fm::LogLevel::kInfo; break;
    case graph::LogSeverity::kWarning: log.level = fm::LogLevel::kWarning; break;
    case graph::LogSeverity::kError: log.level = fm::LogLevel::kError; break;
    case graph::LogSeverity::kCritical: log.level = fm::LogLevel::kFatal; break;
  }
  log.message = line.text;
  log.name = line.instance;
  log.file = line.service;
  return {kLogTopic, line.stamp_ns, fm::encode(log), line.instance};
}

std::string vehicle_frame(std::uint16_t vehicle_id) { return "vehicle/" + std::to_string(vehicle_id); }

double stick_length_m(const graph::VehicleState& s, const ViewParams& p) {
  const double up = (s.attitude * Eigen::Vector3d::UnitZ()).z();  // b3 . e3
  if (!(up > 0.2) || !std::isfinite(s.position_m.z())) return p.stick_rest_length_m;  // on its side: free
  return std::clamp(s.position_m.z() / up, p.stick_min_length_m, p.stick_rest_length_m);
}

SceneBuilder::SceneBuilder(ViewParams params) : p_(std::move(params)) { p_.validate(); }

void SceneBuilder::on_goal(const graph::Goal& goal) { tracks_[goal.vehicle_id].goal = goal; }

foxglove::msg::SceneUpdate SceneBuilder::scene(const graph::VehicleState& state) const {
  fm::SceneUpdate update;
  update.entities.push_back(body(state, p_));
  const auto it = tracks_.find(state.vehicle_id);
  if (it == tracks_.end()) return update;
  if (it->second.goal) update.entities.push_back(goal_entity(state, *it->second.goal, p_));
  if (it->second.trail.size() >= 2) {
    fm::SceneEntity trail;
    trail.timestamp = time_of(state.time.stamp_ns);
    trail.frame_id = p_.world_frame;
    trail.id = "trail/" + std::to_string(state.vehicle_id);
    fm::LinePrimitive line;
    line.type = fm::LineType::kLineStrip;
    line.pose = at(0.0, 0.0, 0.0);
    line.thickness = 2.0;
    line.scale_invariant = true;
    line.color = rgba(0.35, 0.65, 1.0, 0.8);
    for (const auto& [stamp, r] : it->second.trail) line.points.push_back({r.x(), r.y(), r.z()});
    trail.lines.push_back(std::move(line));
    update.entities.push_back(std::move(trail));
  }
  return update;
}

std::vector<ViewMessage> SceneBuilder::on_state(const graph::VehicleState& state) {
  Track& track = tracks_[state.vehicle_id];
  const std::int64_t stamp = state.time.stamp_ns;
  if (!track.trail.empty() && stamp < track.trail.back().first) {
    track.trail.clear();
    track.last_scene_ns.reset();
  }
  if (state.position_m.allFinite()) track.trail.emplace_back(stamp, state.position_m);
  const auto window_ns = static_cast<std::int64_t>(p_.trail_s * 1e9);
  while (!track.trail.empty() && stamp - track.trail.front().first > window_ns) track.trail.pop_front();

  const std::string instance = std::to_string(state.vehicle_id);
  fm::FrameTransforms transforms;
  fm::FrameTransform& t = transforms.transforms.emplace_back();
  t.timestamp = time_of(stamp);
  t.parent_frame_id = p_.world_frame;
  t.child_frame_id = vehicle_frame(state.vehicle_id);
  t.translation = {state.position_m.x(), state.position_m.y(), state.position_m.z()};
  t.rotation = {state.attitude.x(), state.attitude.y(), state.attitude.z(), state.attitude.w()};
  std::vector<ViewMessage> out;
  out.push_back({kTransformsTopic, stamp, fm::encode(transforms), instance});
  // An eighth of the interval early still counts: the states' stamps jitter, and 30 Hz of 60 Hz states must stay every
  // second state, not drift to every third.
  const auto interval_ns = static_cast<std::int64_t>(1e9 / p_.scene_rate_hz * 7.0 / 8.0);
  if (!track.last_scene_ns || stamp - *track.last_scene_ns >= interval_ns || stamp < *track.last_scene_ns) {
    track.last_scene_ns = stamp;
    out.push_back({kSceneTopic, stamp, fm::encode(scene(state)), instance});
  }
  return out;
}

}  // namespace pogo::view
