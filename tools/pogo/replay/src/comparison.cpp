#include "pogo/replay/comparison.hpp"

#include <cmath>
#include <cstring>

namespace pogo::replay {

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

void Comparison::field(const std::string& name, double recorded, double replayed, graph::StampNs stamp) {
  FieldDiff& d = fields_[name];
  if (!same_bits(recorded, replayed)) note(d, std::abs(replayed - recorded), stamp);
}

void Comparison::exact(const std::string& name, std::int64_t recorded, std::int64_t replayed, graph::StampNs stamp) {
  FieldDiff& d = fields_[name];
  if (recorded != replayed) {
    note(d, std::abs(static_cast<double>(replayed) - static_cast<double>(recorded)), stamp);
  }
}

void Comparison::note(FieldDiff& d, double diff, graph::StampNs stamp) {
  if (++d.differing == 1) d.first_stamp_ns = stamp;
  if (diff > d.max_abs || d.first_stamp_ns == stamp) {
    d.max_abs = diff;
    d.at_stamp_ns = stamp;
  }
}

void Comparison::compare(const graph::VehicleState& rec, const graph::VehicleState& out) {
  if (compared_++ == 0) first_output_ns_ = rec.time.stamp_ns;
  const auto t = rec.time.stamp_ns;
  exact("validity", static_cast<int>(rec.validity), static_cast<int>(out.validity), t);
  for (int i = 0; i < 3; ++i) {
    const std::string axis(1, "xyz"[i]);
    field("position_m." + axis, rec.position_m[i], out.position_m[i], t);
    field("velocity_mps." + axis, rec.velocity_mps[i], out.velocity_mps[i], t);
    field("angular_velocity_radps." + axis, rec.angular_velocity_radps[i], out.angular_velocity_radps[i], t);
  }
  field("attitude.w", rec.attitude.w(), out.attitude.w(), t);
  field("attitude.x", rec.attitude.x(), out.attitude.x(), t);
  field("attitude.y", rec.attitude.y(), out.attitude.y(), t);
  field("attitude.z", rec.attitude.z(), out.attitude.z(), t);
  exact("time.mocap_stamp_ns", rec.time.mocap_stamp_ns, out.time.mocap_stamp_ns, t);
  exact("time.mocap_frame", rec.time.mocap_frame, out.time.mocap_frame, t);
}

void Comparison::compare(const graph::ControlCommand& rec, const graph::ControlCommand& out) {
  if (compared_++ == 0) first_output_ns_ = rec.time.stamp_ns;
  const auto t = rec.time.stamp_ns;
  exact("kind", static_cast<int>(rec.kind), static_cast<int>(out.kind), t);
  exact("phase", static_cast<int>(rec.phase), static_cast<int>(out.phase), t);
  field("thrust_n", rec.thrust_n, out.thrust_n, t);
  field("roll_rad", rec.roll_rad, out.roll_rad, t);
  field("pitch_rad", rec.pitch_rad, out.pitch_rad, t);
  field("yaw_rad", rec.yaw_rad, out.yaw_rad, t);
  field("yaw_rate_radps", rec.yaw_rate_radps, out.yaw_rate_radps, t);
  exact("goal_stamp_ns", rec.goal_stamp_ns, out.goal_stamp_ns, t);
  exact("time.mocap_stamp_ns", rec.time.mocap_stamp_ns, out.time.mocap_stamp_ns, t);
  exact("time.mocap_frame", rec.time.mocap_frame, out.time.mocap_frame, t);
}

bool Comparison::bit_identical() const {
  if (inputs_missing_ != 0 || outputs_missing_ != 0) return false;
  for (const auto& [name, d] : fields_) {
    if (d.differing != 0) return false;
  }
  return true;
}

}  // namespace pogo::replay
