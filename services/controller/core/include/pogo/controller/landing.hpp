#pragma once
// How a land goal brings the vehicle down, once the flight controller's precedence lets it fly (flight_controller.hpp).
// A pogo stick cannot stand unpowered: a vehicle whose motors stop on the floor falls on its side. So a landing ends on
// the vehicle's stand when it has one, and otherwise as gently as the controller can make it.
//
// Onto its stand (LandParams' stand: where the centre of mass is when the stand holds the vehicle, as mocap shows it
// sitting there): the setpoint goes in a straight line at speed_mps to approach_height_m above the stand; once the
// vehicle is within stand_tolerance_m of that point's x and y (or approach_settle_s after the setpoint got there) it
// falls at touch_speed_mps, on below the stand, so that the stand, not the rotors, carries the vehicle at the end. Held:
// states within stand_tolerance_m of the stand's position, slower than kHeldSpeedMps, for held_s: then the motors may
// go off. A vehicle more than miss_below_m below the stand has missed it: the landing goes on onto the floor,
// said once (missed()).
//
// Onto the floor (no stand, or missed): the setpoint falls at speed_mps to touch_height_m, then at touch_speed_mps, at
// the goal's x and y, on below the ground (a mass error cannot leave the vehicle hovering short); the motors may go
// off once the foot carries the vehicle: its centre of mass at or below foot_loaded_height_m (the spring's free length
// less its sag under part of the weight). The fall onto its side starts from there, upright and still, at the touch speed.
//
// Pure: the ramps run on the states' stamps, so a recorded run lands the same way again.

#include <Eigen/Core>
#include <optional>
#include <string>

#include "pogo/graph/samples.hpp"

namespace pogo::controller {

struct LandParams {
  double speed_mps = 0.2;            ///< the setpoint's speed down (and to above the stand)
  double landed_height_m = 0.03;     ///< at or below: the vehicle is down (a safe level's or a restored goal's check)
  double foot_loaded_height_m = 0.0175;  ///< a floor landing at or below: the foot carries the vehicle, motors off
  double touch_height_m = 0.06;      ///< above its support (floor or stand) this high, the setpoint slows to touch_speed_mps
  double touch_speed_mps = 0.05;     ///< the last centimetres onto the foot, or into the stand
  double approach_height_m = 0.1;    ///< a stand is approached from this far above it
  double approach_settle_s = 3.0;    ///< the most the approach waits over the stand for the vehicle to settle
  double stand_tolerance_m = 0.01;   ///< held within this of the stand's position
  double miss_below_m = 0.03;        ///< this far below the stand, the vehicle passed beside it (missed)
  double held_s = 0.2;               ///< held this long: the motors go off
  std::optional<Eigen::Vector3d> stand_m;  ///< the vehicle's stand (this controller's vehicle), if it has one
  void validate() const;  ///< std::invalid_argument naming land.<key> (the stand is checked where stands: is read)
};

/// The vehicle slower than this may count as held by its stand [m/s].
inline constexpr double kHeldSpeedMps = 0.05;

/// Whether the state shows the vehicle sitting on its stand: within stand_tolerance_m of it, slower than kHeldSpeedMps.
bool held_by_stand(const LandParams& p, const graph::VehicleState& s);

/// What the landing wants now: where the position law is to take the vehicle, or that it is down (motors off).
struct LandStep {
  Eigen::Vector3d target_m = Eigen::Vector3d::Zero();
  std::optional<std::string> landed;  ///< down, and how ("on its stand", "on the floor")
};

class Landing {
 public:
  /// Begins at `from` (the state the landing began on); `at_m`: the goal's x and y (used for the floor).
  Landing(const LandParams& p, const graph::VehicleState& from, const Eigen::Vector3d& at_m);

  LandStep step(const graph::VehicleState& s);
  /// Once, when the vehicle has missed its stand: what happened, for the log; nullopt otherwise.
  std::optional<std::string> take_missed();
  bool onto_stand() const { return phase_ == Phase::kApproach || phase_ == Phase::kOntoStand; }

 private:
  enum class Phase { kApproach, kOntoStand, kFloor };
  static double seconds(graph::StampNs from_ns, graph::StampNs to_ns);
  void to_floor(const graph::VehicleState& s, double from_z_m);
  /// The setpoint's height t_s into the current phase, coming down onto a support at support_z_m.
  double descent_z(double t_s, double support_z_m) const;

  LandParams p_;
  Phase phase_;
  Eigen::Vector3d from_m_;
  Eigen::Vector3d approach_m_ = Eigen::Vector3d::Zero();
  Eigen::Vector2d floor_xy_m_;
  graph::StampNs since_ns_;                 ///< the current phase's start (state stamp)
  double phase_start_z_m_ = 0.0;            ///< the setpoint's height as the phase began
  std::optional<graph::StampNs> reached_ns_;///< the approach's setpoint got above the stand
  std::optional<graph::StampNs> held_since_ns_;
  std::optional<std::string> missed_;
};

}  // namespace pogo::controller
