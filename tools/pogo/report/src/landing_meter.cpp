#include "pogo/report/landing_meter.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "pogo/graph/attitude.hpp"

namespace pogo::report {

bool LandingOutcome::upright() const { return end_tilt_deg < LandingMeter::kUprightDeg; }

std::string describe(const LandingOutcome& o) {
  char b[192];
  std::snprintf(b, sizeof b, "%s at z %.3f m (%.1f deg); the body's impact %.2f m/s, tilt rate up to %.1f rad/s",
                o.upright() ? "upright" : "on its side", o.end_height_m, o.end_tilt_deg, o.impact_speed_mps, o.peak_tilt_rate_radps);
  return b;
}

void LandingMeter::add(const LandingSample& s) {
  samples_.push_back(s);
  const bool still = s.motors_off && s.v_mps.norm() < kRestSpeedMps && s.tilt_rate_radps < kRestTiltRateRadps;
  if (!still) {
    rest_since_s_.reset();
  } else if (!rest_since_s_) {
    rest_since_s_ = s.t_s;
  }
}

std::optional<LandingOutcome> LandingMeter::outcome() const {
  if (!rest_since_s_ || samples_.back().t_s - *rest_since_s_ < kRestS) return std::nullopt;
  const LandingSample& end = samples_.back();
  LandingOutcome o;
  o.end_height_m = end.r_m.z();
  o.end_tilt_deg = graph::tilt_deg(end.body_up);
  // From the last sample above the final drop on: the arrival and whatever followed it.
  auto first = samples_.begin();
  for (auto it = samples_.begin(); it != samples_.end(); ++it) {
    if (it->r_m.z() > end.r_m.z() + kFinalDropM) first = it + 1;
  }
  for (auto it = first; it != samples_.end(); ++it) {
    o.peak_tilt_rate_radps = std::max(o.peak_tilt_rate_radps, it->tilt_rate_radps);
    o.impact_speed_mps = std::max(o.impact_speed_mps, it->v_mps.norm());
  }
  return o;
}

}  // namespace pogo::report
