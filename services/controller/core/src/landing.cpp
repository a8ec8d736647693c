#include "pogo/controller/landing.hpp"

#include <algorithm>
#include <cmath>

#include "printf_string.hpp"

namespace pogo::controller {

bool held_by_stand(const LandParams& p, const graph::VehicleState& s) {
  return p.stand_m && (s.position_m - *p.stand_m).norm() <= p.stand_tolerance_m && s.velocity_mps.norm() <= kHeldSpeedMps;
}

Landing::Landing(const LandParams& p, const graph::VehicleState& from, const Eigen::Vector3d& at_m)
    : p_(p),
      phase_(p.stand_m ? Phase::kApproach : Phase::kFloor),
      from_m_(from.position_m),
      floor_xy_m_(at_m.head<2>()),
      since_ns_(from.time.stamp_ns),
      phase_start_z_m_(from.position_m.z()) {
  if (p_.stand_m) approach_m_ = *p_.stand_m + Eigen::Vector3d(0.0, 0.0, p_.approach_height_m);
}

double Landing::descent_z(double t_s, double support_z_m) const {
  // At speed_mps down to touch_height_m above the support, then at touch_speed_mps, on below it.
  const double fast_s = std::max(0.0, phase_start_z_m_ - support_z_m - p_.touch_height_m) / p_.speed_mps;
  if (t_s <= fast_s) return phase_start_z_m_ - p_.speed_mps * t_s;
  return std::min(phase_start_z_m_, support_z_m + p_.touch_height_m) - p_.touch_speed_mps * (t_s - fast_s);
}

double Landing::seconds(graph::StampNs from_ns, graph::StampNs to_ns) { return 1e-9 * static_cast<double>(to_ns - from_ns); }

void Landing::to_floor(const graph::VehicleState& s, double from_z_m) {
  phase_ = Phase::kFloor;
  floor_xy_m_ = s.position_m.head<2>();  // beside the stand it missed: straight down from where it is
  since_ns_ = s.time.stamp_ns;
  phase_start_z_m_ = from_z_m;
}

LandStep Landing::step(const graph::VehicleState& s) {
  const double t_s = std::max(0.0, seconds(since_ns_, s.time.stamp_ns));
  LandStep out;
  if (phase_ == Phase::kApproach) {
    const Eigen::Vector3d path = approach_m_ - from_m_;
    const double along = std::min(p_.speed_mps * t_s, path.norm());
    out.target_m = path.norm() > 0.0 ? Eigen::Vector3d(from_m_ + path.normalized() * along) : approach_m_;
    if (along < path.norm()) return out;
    if (!reached_ns_) reached_ns_ = s.time.stamp_ns;
    const bool over = (s.position_m.head<2>() - approach_m_.head<2>()).norm() <= p_.stand_tolerance_m;
    if (!over && seconds(*reached_ns_, s.time.stamp_ns) < p_.approach_settle_s) return out;
    phase_ = Phase::kOntoStand;
    since_ns_ = s.time.stamp_ns;
    phase_start_z_m_ = approach_m_.z();
    return step(s);
  }
  if (phase_ == Phase::kOntoStand) {
    const Eigen::Vector3d& stand = *p_.stand_m;
    const double z = descent_z(t_s, stand.z());
    out.target_m = Eigen::Vector3d(stand.x(), stand.y(), z);
    if (held_by_stand(p_, s)) {
      if (!held_since_ns_) held_since_ns_ = s.time.stamp_ns;
      if (seconds(*held_since_ns_, s.time.stamp_ns) >= p_.held_s) {
        out.landed = fmt("on its stand at (%.3f, %.3f, %.3f)", stand.x(), stand.y(), stand.z());
      }
    } else {
      held_since_ns_.reset();
    }
    if (s.position_m.z() < stand.z() - p_.miss_below_m) {
      missed_ = fmt("missed its stand at (%.3f, %.3f, %.3f): %.3f m off its centre, %.3f m below it; landing on the floor",
                    stand.x(), stand.y(), stand.z(), (s.position_m.head<2>() - stand.head<2>()).norm(), stand.z() - s.position_m.z());
      to_floor(s, std::min(z, s.position_m.z()));
      return step(s);
    }
    return out;
  }
  out.target_m = Eigen::Vector3d(floor_xy_m_.x(), floor_xy_m_.y(), descent_z(t_s, 0.0));
  if (s.position_m.z() <= p_.foot_loaded_height_m) out.landed = "on the floor";
  return out;
}

std::optional<std::string> Landing::take_missed() {
  std::optional<std::string> m;
  m.swap(missed_);
  return m;
}

}  // namespace pogo::controller
