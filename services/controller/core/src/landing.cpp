#include "pogo/controller/landing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace pogo::controller {
namespace {

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(what);
}

bool positive(double v) { return std::isfinite(v) && v > 0.0; }

std::string fmt(const char* format, auto... args) {
  char b[256];
  std::snprintf(b, sizeof b, format, args...);
  return b;
}

}  // namespace

void LandParams::validate() const {
  require(positive(speed_mps), "land.speed_mps must be positive and finite");
  require(positive(landed_height_m), "land.landed_height_m must be positive and finite");
  require(positive(foot_loaded_height_m) && foot_loaded_height_m <= landed_height_m,
          "land.foot_loaded_height_m must be positive and at most land.landed_height_m");
  require(positive(touch_height_m), "land.touch_height_m must be positive and finite");
  require(positive(touch_speed_mps) && touch_speed_mps <= speed_mps, "land.touch_speed_mps must be positive and at most land.speed_mps");
  require(positive(approach_height_m), "land.approach_height_m must be positive and finite");
  require(positive(approach_settle_s), "land.approach_settle_s must be positive and finite");
  require(positive(stand_tolerance_m), "land.stand_tolerance_m must be positive and finite");
  require(positive(held_s), "land.held_s must be positive and finite");
  require(!stand_m || (stand_m->allFinite() && stand_m->z() > landed_height_m),
          "stands: a stand's position_m must be finite and above land.landed_height_m");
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
    const double above_m = phase_start_z_m_ - stand.z();
    const double fast_s = std::max(0.0, above_m - p_.touch_height_m) / p_.speed_mps;
    const double z = t_s <= fast_s ? phase_start_z_m_ - p_.speed_mps * t_s
                                   : std::min(phase_start_z_m_, stand.z() + p_.touch_height_m) - p_.touch_speed_mps * (t_s - fast_s);
    out.target_m = Eigen::Vector3d(stand.x(), stand.y(), z);
    const bool in_place = (s.position_m - stand).norm() <= p_.stand_tolerance_m;
    if (in_place && s.velocity_mps.norm() <= kHeldSpeedMps) {
      if (!held_since_ns_) held_since_ns_ = s.time.stamp_ns;
      if (seconds(*held_since_ns_, s.time.stamp_ns) >= p_.held_s) {
        out.landed = fmt("on its stand at (%.3f, %.3f, %.3f)", stand.x(), stand.y(), stand.z());
      }
    } else {
      held_since_ns_.reset();
    }
    if (s.position_m.z() < stand.z() - p_.stand_tolerance_m) {
      missed_ = fmt("missed its stand at (%.3f, %.3f, %.3f): %.3f m off its centre, %.3f m below it; landing on the floor",
                    stand.x(), stand.y(), stand.z(), (s.position_m.head<2>() - stand.head<2>()).norm(), stand.z() - s.position_m.z());
      to_floor(s, std::min(z, s.position_m.z()));
      return step(s);
    }
    return out;
  }
  const double fast_s = std::max(0.0, phase_start_z_m_ - p_.touch_height_m) / p_.speed_mps;
  const double z = t_s <= fast_s ? phase_start_z_m_ - p_.speed_mps * t_s
                                 : std::min(phase_start_z_m_, p_.touch_height_m) - p_.touch_speed_mps * (t_s - fast_s);
  out.target_m = Eigen::Vector3d(floor_xy_m_.x(), floor_xy_m_.y(), z);
  if (s.position_m.z() <= p_.foot_loaded_height_m) out.landed = "on the floor";
  return out;
}

std::optional<std::string> Landing::take_missed() {
  std::optional<std::string> m;
  m.swap(missed_);
  return m;
}

}  // namespace pogo::controller
