#pragma once
// When a vehicle that lost its state reaches the ground: dead reckoning of the safe level's descent, so the
// controller can stop the motors at touchdown instead of after a fixed time (which, from a hover, ran on into
// the spring's rebound and cut the motors about 0.12 m up).
//
// The vertical motion is integrated in closed form, stretch by stretch: from the last measured state flown on, under
// each thrust the firmware was given since (it holds a setpoint until the next one: the commands flown on the
// estimator's predicted states after the mocap went), along the body axis of its state; then, from the safe level's
// first setpoint, level at the safe thrust. (One newest thrust for the whole first stretch put a touchdown after a
// loss in the climb off the spring 47 ms late, the motors off in the rebound at 3.9 cm.) Drag, rotor lag and the attitude's settling are
// neglected: over the second or so of a descent from the goal box they move the touchdown by a few
// milliseconds on the plant (services/controller/core/test/test_safe_descent.cpp measures it).

#include <cstddef>
#include <optional>
#include <vector>

#include "pogo/graph/ids.hpp"

namespace pogo::controller {

/// A thrust commanded after the last measured state, held from stamp_ns until the next.
struct ThrustStep {
  graph::StampNs stamp_ns = 0;
  double thrust_n = 0.0;
  double b3_z = 1.0;
};

/// The last measured state the controller flew on, the thrust it commanded with it, and those it commanded since.
struct LastFlight {
  graph::StampNs stamp_ns = 0;  ///< when the state arrived (the controller's clock, as the time it is predicted to)
  double z_m = 0.0;          ///< height of the centre of mass
  double vz_mps = 0.0;       ///< vertical velocity, up positive
  double b3_z = 1.0;         ///< the body axis's vertical component (cosine of the tilt)
  double thrust_n = 0.0;     ///< commanded with this state, held until the first of `then`
  std::vector<ThrustStep> then;  ///< in time order, at most kMaxThrustSteps (later ones update the last)
  static constexpr std::size_t kMaxThrustSteps = 256;
  /// A thrust commanded at stamp_ns (on a predicted state).
  void commanded(graph::StampNs stamp_ns, double thrust_n, double b3_z);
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
