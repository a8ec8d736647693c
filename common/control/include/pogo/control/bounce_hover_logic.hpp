#pragma once
// The phase machine of the Bounce-Hover Controller (paper section IV and its flowchart).
//
// It sees only what the motion capture gives (position, velocity, body axis, angular rate): contact is
// inferred from geometry, never sensed. The spring is taken to touch the ground when the distance from
// the centre of mass to the ground along the body axis, z / (b3 . e3), drops to l0.
//
//   HOVER       --inside the sphere, |w| and |v| under their thresholds-->  DESCEND   (attitude only)
//   DESCEND     --spring reaches the ground-->                              COMPRESSION (attitude only)
//   COMPRESSION --vertical velocity turns upward-->                         REBOUND   (position control)
//   REBOUND     --spring leaves the ground-->                               ASCEND    (position control)
//   ASCEND      --back inside the sphere-->                                 HOVER
//
// Re-engagement: the paper resumes position control at the start of rebound. The authors' simulator
// ("touchdown" re-engagement) resumes it one sample after the spring first touches, or at once on
// bottoming out at l_min.

#include <Eigen/Core>
#include <cstdint>

namespace pogo::control {

enum class Phase : std::uint8_t { kHover = 0, kDescend = 1, kCompression = 2, kRebound = 3, kAscend = 4 };
const char* phase_name(Phase p);

enum class Reengage : std::uint8_t { kRebound, kTouchdown };

struct BounceHoverParams {
  double sphere_radius_m = 0.03;   ///< r: drop only from within this distance of the goal
  double max_rate_radps = 0.05;    ///< drop only while |w| is below this
  double max_speed_mps = 0.01;     ///< drop only while |v| is below this
  double rest_length_m = 0.05;     ///< l0 of the pogo, for inferring contact
  double min_length_m = 0.01;      ///< l_min, for inferring bottom-out
  double descend_thrust_n = 0.0;   ///< epsilon: collective thrust while descending
  Reengage reengage = Reengage::kRebound;
  void validate() const;
};

struct Observation {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  double body_axis_up = 1.0;    ///< b3 . e3, the cosine of the tilt
  double rate_norm_radps = 0.0; ///< |w|
};

struct Decision {
  Phase phase = Phase::kHover;
  bool position_control = true;  ///< false: attitude-only with the descend thrust
};

class BounceHoverLogic {
 public:
  explicit BounceHoverLogic(const BounceHoverParams& params);

  /// One control sample. With bounce disabled the logic holds HOVER (a hover-only controller).
  Decision update(const Observation& obs, const Eigen::Vector3d& goal_m, bool bounce_enabled);

  Phase phase() const { return phase_; }
  int drops() const { return drops_; }
  const BounceHoverParams& params() const { return p_; }
  void reset();

 private:
  bool may_drop(const Observation& obs, const Eigen::Vector3d& goal_m) const;

  BounceHoverParams p_;
  Phase phase_ = Phase::kHover;
  int drops_ = 0;
};

}  // namespace pogo::control
