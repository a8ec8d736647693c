#pragma once
// The Bounce-Hover Controller: the BHC phase machine switching between position and attitude-only
// control, ending in rotor-force commands through the vehicle's allocation.

#include <Eigen/Core>

#include "pogo/control/bounce_hover_logic.hpp"
#include "pogo/control/geometric_controller.hpp"
#include "pogo/control/planar_controller.hpp"
#include "pogo/model/params.hpp"
#include "pogo/model/rotor_allocation.hpp"

namespace pogo::control {

/// kPaper: the paper's BHC (level attitude while descending, position control from rebound, rotor
/// limits respected with attitude priority). kNotebook: the authors' simulator (attitude setpoint
/// still taken from the position law while descending, position control from touchdown, rotor
/// commands left unlimited for the plant to clamp).
enum class Variant { kPaper, kNotebook };

struct PlanarCommand {
  Eigen::Vector2d rotor_n = Eigen::Vector2d::Zero();
  PlanarWrench wrench;
  Phase phase = Phase::kHover;
};

class PlanarBounceHoverController {
 public:
  PlanarBounceHoverController(const PlanarGains& gains, const BounceHoverParams& bhc, const model::PlanarParams& vehicle,
                              Variant variant);

  PlanarCommand update(const model::PlanarState& s, double goal_x_m, double goal_z_m, bool bounce_enabled);
  const BounceHoverLogic& logic() const { return logic_; }

 private:
  PlanarController control_;
  BounceHoverLogic logic_;
  model::RotorAllocation<2> allocation_;
  Variant variant_;
};

struct QuadCommand {
  Eigen::Vector4d rotor_n = Eigen::Vector4d::Zero();
  AttitudeWrench wrench;
  Phase phase = Phase::kHover;
};

class BounceHoverController {
 public:
  BounceHoverController(const GeometricGains& gains, const BounceHoverParams& bhc, const model::QuadParams& vehicle);

  QuadCommand update(const model::RigidState& s, const Eigen::Vector3d& goal_m, double yaw_rad, bool bounce_enabled);
  const BounceHoverLogic& logic() const { return logic_; }

 private:
  GeometricController control_;
  BounceHoverLogic logic_;
  model::RotorAllocation<4> allocation_;
};

}  // namespace pogo::control
