#include "pogo/service/convert.hpp"

#include <cmath>

namespace pogo::service {
namespace {

msg::Vector3 vec(const Eigen::Vector3d& v) {
  msg::Vector3 m;
  m.x(v.x());
  m.y(v.y());
  m.z(v.z());
  return m;
}

Eigen::Vector3d vec(const msg::Vector3& m) { return {m.x(), m.y(), m.z()}; }

msg::Quaternion quat(const Eigen::Quaterniond& q) {
  msg::Quaternion m;
  m.x(q.x());
  m.y(q.y());
  m.z(q.z());
  m.w(q.w());
  return m;
}

// A quaternion from the wire must be finite and close to unit norm. It is kept bit for bit, not
// renormalised: the conversion is then the exact inverse of to_msg, so a replay compares a core's output
// with what it published (renormalising moves ~1 in 1,000 unit quaternions by an ulp) and feeds a core
// exactly what it received. The cores normalise what they use.
std::optional<Eigen::Quaterniond> quat(const msg::Quaternion& m) {
  const Eigen::Quaterniond q(m.w(), m.x(), m.y(), m.z());
  if (!q.coeffs().allFinite() || std::abs(q.norm() - 1.0) > 1e-3) return std::nullopt;
  return q;
}

msg::Provenance prov(const graph::Provenance& p) {
  msg::Provenance m;
  m.stamp_ns(p.stamp_ns);
  m.mocap_stamp_ns(p.mocap_stamp_ns);
  m.mocap_frame(p.mocap_frame);
  m.trigger_stamp_ns(p.trigger_stamp_ns);
  return m;
}

graph::Provenance prov(const msg::Provenance& m) { return {m.stamp_ns(), m.mocap_stamp_ns(), m.mocap_frame(), m.trigger_stamp_ns()}; }

bool finite(std::initializer_list<double> values) {
  for (double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

}  // namespace

msg::MocapPose to_msg(const graph::Pose& p) {
  msg::MocapPose m;
  m.vehicle_id(p.vehicle_id);
  m.time(prov(p.time));
  m.position_m(vec(p.position_m));
  m.attitude(quat(p.attitude));
  m.mean_error_m(p.mean_error_m);
  m.tracking_valid(p.tracking_valid);
  return m;
}

std::optional<graph::Pose> from_msg(const msg::MocapPose& m) {
  const auto q = quat(m.attitude());
  const Eigen::Vector3d r = vec(m.position_m());
  if (!q || !r.allFinite() || !std::isfinite(m.mean_error_m())) return std::nullopt;
  return graph::Pose{m.vehicle_id(), prov(m.time()), r, *q, m.mean_error_m(), m.tracking_valid()};
}

msg::VehicleState to_msg(const graph::State& s) {
  msg::VehicleState m;
  m.vehicle_id(s.vehicle_id);
  m.time(prov(s.time));
  m.position_m(vec(s.position_m));
  m.velocity_mps(vec(s.velocity_mps));
  m.attitude(quat(s.attitude));
  m.angular_velocity_radps(vec(s.angular_velocity_radps));
  m.validity(static_cast<msg::StateValidity>(s.validity));
  return m;
}

std::optional<graph::State> from_msg(const msg::VehicleState& m) {
  const auto q = quat(m.attitude());
  graph::State s;
  s.vehicle_id = m.vehicle_id();
  s.time = prov(m.time());
  s.position_m = vec(m.position_m());
  s.velocity_mps = vec(m.velocity_mps());
  s.angular_velocity_radps = vec(m.angular_velocity_radps());
  const auto v = static_cast<int>(m.validity());
  if (!q || v < 0 || v > 2 || !s.position_m.allFinite() || !s.velocity_mps.allFinite() ||
      !s.angular_velocity_radps.allFinite()) {
    return std::nullopt;
  }
  s.attitude = *q;
  s.validity = static_cast<graph::StateValidity>(v);
  return s;
}

msg::ControlCommand to_msg(const graph::Command& c) {
  msg::ControlCommand m;
  m.vehicle_id(c.vehicle_id);
  m.time(prov(c.time));
  m.kind(static_cast<msg::CommandKind>(c.kind));
  m.thrust_n(c.thrust_n);
  m.roll_rad(c.roll_rad);
  m.pitch_rad(c.pitch_rad);
  m.yaw_rad(c.yaw_rad);
  m.yaw_rate_radps(c.yaw_rate_radps);
  m.phase(static_cast<msg::BhcPhase>(c.phase));
  m.goal_stamp_ns(c.goal_stamp_ns);
  return m;
}

std::optional<graph::Command> from_msg(const msg::ControlCommand& m) {
  const auto kind = static_cast<int>(m.kind());
  const auto phase = static_cast<int>(m.phase());
  if (kind < 0 || kind > 3 || phase < 0 || phase > 4 ||
      !finite({m.thrust_n(), m.roll_rad(), m.pitch_rad(), m.yaw_rad(), m.yaw_rate_radps()})) {
    return std::nullopt;
  }
  graph::Command c;
  c.vehicle_id = m.vehicle_id();
  c.time = prov(m.time());
  c.kind = static_cast<graph::CommandKind>(kind);
  c.thrust_n = m.thrust_n();
  c.roll_rad = m.roll_rad();
  c.pitch_rad = m.pitch_rad();
  c.yaw_rad = m.yaw_rad();
  c.yaw_rate_radps = m.yaw_rate_radps();
  c.phase = static_cast<control::Phase>(phase);
  c.goal_stamp_ns = m.goal_stamp_ns();
  return c;
}

msg::Goal to_msg(const graph::Goal& g) {
  msg::Goal m;
  m.vehicle_id(g.vehicle_id);
  m.stamp_ns(g.stamp_ns);
  m.x_m(g.position_m.x());
  m.y_m(g.position_m.y());
  m.z_m(g.position_m.z());
  m.yaw_rad(g.yaw_rad);
  m.mode(static_cast<msg::GoalMode>(g.mode));
  m.request_id(g.request_id);
  m.requester(g.requester.substr(0, 64));
  m.origin(static_cast<msg::GoalOrigin>(g.origin));
  return m;
}

std::optional<graph::Goal> from_msg(const msg::Goal& m) {
  const auto mode = static_cast<int>(m.mode());
  const auto origin = static_cast<int>(m.origin());
  if (mode < 0 || mode > 3 || origin < 0 || origin > 1 || !finite({m.x_m(), m.y_m(), m.z_m(), m.yaw_rad()})) {
    return std::nullopt;
  }
  return graph::Goal{m.vehicle_id(), m.stamp_ns(), Eigen::Vector3d(m.x_m(), m.y_m(), m.z_m()), m.yaw_rad(),
                     static_cast<graph::GoalMode>(mode), m.request_id(), m.requester().to_string(),
                     static_cast<graph::GoalOrigin>(origin)};
}

}  // namespace pogo::service
