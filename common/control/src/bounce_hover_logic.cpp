#include "pogo/control/bounce_hover_logic.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace pogo::control {

const char* phase_name(Phase p) {
  switch (p) {
    case Phase::kHover: return "HOVER";
    case Phase::kDescend: return "DESCEND";
    case Phase::kCompression: return "COMPRESSION";
    case Phase::kRebound: return "REBOUND";
    case Phase::kAscend: return "ASCEND";
  }
  return "UNKNOWN";
}

void BounceHoverParams::validate() const {
  const auto pos = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!pos(sphere_radius_m)) throw std::invalid_argument("bhc.sphere_radius_m must be positive and finite");
  if (!pos(max_rate_radps)) throw std::invalid_argument("bhc.max_rate_radps must be positive and finite");
  if (!pos(max_speed_mps)) throw std::invalid_argument("bhc.max_speed_mps must be positive and finite");
  if (!pos(rest_length_m)) throw std::invalid_argument("pogo.rest_length_m must be positive and finite");
  if (!pos(min_length_m) || min_length_m >= rest_length_m) {
    throw std::invalid_argument("pogo.min_length_m must be positive and below pogo.rest_length_m");
  }
  if (!std::isfinite(descend_thrust_n) || descend_thrust_n < 0.0) {
    throw std::invalid_argument("bhc.descend_thrust_n must be non-negative and finite");
  }
}

BounceHoverLogic::BounceHoverLogic(const BounceHoverParams& params) : p_(params) { p_.validate(); }

void BounceHoverLogic::reset() {
  phase_ = Phase::kHover;
  drops_ = 0;
}

bool BounceHoverLogic::may_drop(const Observation& obs, const Eigen::Vector3d& goal_m) const {
  return (goal_m - obs.position_m).norm() < p_.sphere_radius_m && obs.rate_norm_radps < p_.max_rate_radps &&
         obs.velocity_mps.norm() < p_.max_speed_mps;
}

Decision BounceHoverLogic::update(const Observation& obs, const Eigen::Vector3d& goal_m, bool bounce_enabled) {
  if (!bounce_enabled) {
    phase_ = Phase::kHover;
    return Decision{phase_, true};
  }
  const double spring_length =
      obs.body_axis_up > 0.0 ? obs.position_m.z() / obs.body_axis_up : std::numeric_limits<double>::infinity();
  const bool touching = spring_length <= p_.rest_length_m;
  const bool notebook = p_.reengage == Reengage::kTouchdown;
  bool position = true;

  switch (phase_) {
    case Phase::kAscend:
      if ((goal_m - obs.position_m).norm() >= p_.sphere_radius_m) break;
      phase_ = Phase::kHover;
      [[fallthrough]];
    case Phase::kHover:
      if (may_drop(obs, goal_m)) {
        phase_ = Phase::kDescend;
        ++drops_;
        position = false;
      }
      break;
    case Phase::kDescend:
      position = false;
      if (notebook && spring_length <= p_.min_length_m && obs.velocity_mps.z() < 0.0) {
        phase_ = Phase::kCompression;
        position = true;
      } else if (touching) {
        phase_ = Phase::kCompression;
      }
      break;
    case Phase::kCompression:
      if (!touching) {
        phase_ = Phase::kAscend;
      } else if (obs.velocity_mps.z() >= 0.0) {
        phase_ = Phase::kRebound;
      } else {
        position = notebook;
      }
      break;
    case Phase::kRebound:
      if (!touching) phase_ = Phase::kAscend;
      break;
  }
  return Decision{phase_, position};
}

}  // namespace pogo::control
