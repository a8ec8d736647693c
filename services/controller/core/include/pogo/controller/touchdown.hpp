#pragma once
// When a vehicle that lost its state reaches the ground: dead reckoning of the safe level's descent, so the
// controller can stop the motors at touchdown instead of after a fixed time (which, from a hover, ran on into
// the spring's rebound and cut the motors about 0.12 m up).
//
// The vertical motion is integrated in closed form in two stretches: from the last measured state flown on,
// under the newest thrust the firmware was given (it holds a setpoint until the next one), along the body axis
// of that state; then, from the safe level's first setpoint, level at the safe thrust. Drag, rotor lag and the attitude's settling are
// neglected: over the second or so of a descent from the goal box they move the touchdown by a few
// milliseconds on the plant (services/controller/core/test/test_safe_descent.cpp measures it).

#include <optional>

#include "pogo/graph/ids.hpp"

namespace pogo::controller {

/// The last measured state the controller flew on, and the newest thrust it commanded.
struct LastFlight {
  graph::StampNs stamp_ns = 0;  ///< when the state arrived (the controller's clock, as the time it is predicted to)
  double z_m = 0.0;          ///< height of the centre of mass
  double vz_mps = 0.0;       ///< vertical velocity, up positive
  double b3_z = 1.0;         ///< the body axis's vertical component (cosine of the tilt)
  double thrust_n = 0.0;     ///< the newest commanded, which the firmware holds
};

struct SinkModel {
  double mass_kg = 0.0;
  double gravity_mps2 = 0.0;
  double level_thrust_n = 0.0;     ///< the safe level's thrust; below the weight, so it sinks
  double contact_height_m = 0.0;   ///< the centre of mass's height when the foot touches, level
};

/// When the foot touches the ground in a safe level begun at level_from_ns after `last`; `last.stamp_ns` when it
/// was touching already. nullopt when the thrusts would never bring it down (a level thrust at or above the weight).
std::optional<graph::StampNs> predicted_touchdown_ns(const LastFlight& last, graph::StampNs level_from_ns,
                                                     const SinkModel& model);

}  // namespace pogo::controller
