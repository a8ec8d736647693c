#pragma once
// How a landing ended, from the vehicle's samples after the land goal (the emulator's truth, or in a lab the states):
// upright or on its side, and how hard: the fastest the body axis turned (its tilt rate) and the body's fastest speed
// over its last kFinalDropM above where it came to rest (the foot's arrival in a stand; on the floor, the fall onto its
// side). At rest: motors off, slower than kRestSpeedMps and kRestTiltRateRadps for kRestS. Pure.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace pogo::report {

struct LandingSample {
  double t_s = 0.0;
  Eigen::Vector3d r_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_mps = Eigen::Vector3d::Zero();
  double body_up = 1.0;          ///< cosine of the body axis' angle from up
  double tilt_rate_radps = 0.0;  ///< how fast the body axis turns: the angular velocity across it
  bool motors_off = false;
};

struct LandingOutcome {
  double end_tilt_deg = 0.0;          ///< the body axis from up, at rest
  double end_height_m = 0.0;          ///< the centre of mass, at rest
  double peak_tilt_rate_radps = 0.0;
  double impact_speed_mps = 0.0;
  /// Upright: within kUprightDeg of up at rest (a pogo stick on its side lies at 87-90 deg).
  bool upright() const;
};

/// One line: "upright at z 0.100 m (0.0 deg); the body's impact 0.05 m/s, tilt rate up to 0.0 rad/s".
std::string describe(const LandingOutcome& o);

class LandingMeter {
 public:
  static constexpr double kFinalDropM = 0.05;
  /// Above what a still vehicle's estimated state shows (mocap noise through the estimator's filter), below any fall.
  static constexpr double kRestSpeedMps = 0.05;
  static constexpr double kRestTiltRateRadps = 0.5;
  static constexpr double kRestS = 0.2;
  static constexpr double kUprightDeg = 30.0;

  void add(const LandingSample& s);
  /// Once the vehicle has been at rest for kRestS: how the landing ended.
  std::optional<LandingOutcome> outcome() const;

 private:
  std::vector<LandingSample> samples_;
  std::optional<double> rest_since_s_;
};

}  // namespace pogo::report
