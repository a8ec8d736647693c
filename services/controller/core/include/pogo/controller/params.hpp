#pragma once
// Parameters of the off-board controller core (deploy/controller.yaml). SI units, the unit in every name.
// validate() throws std::invalid_argument naming the field; load_params() turns that and every file
// problem into a config::ParamError naming the file and the key.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pogo/config/param_file.hpp"
#include "pogo/control/bounce_hover_logic.hpp"
#include "pogo/controller/battery_guard.hpp"
#include "pogo/controller/landing.hpp"
#include "pogo/controller/vehicle_condition.hpp"

namespace pogo::controller {

/// Only the position half of the geometric controller runs off-board: the firmware closes the attitude
/// loop, so its attitude gains and the inertia are not ours to set.
struct PositionGains {
  Eigen::Vector3d kp_pos_1ps2{7.0, 7.0, 7.0};
  Eigen::Vector3d kd_pos_1ps{4.0, 4.0, 4.0};
};

struct HeadingParams {
  double yaw_gain_1ps = 2.0;             ///< yaw rate per radian of heading error
  double max_yaw_rate_radps = 1.5;
};

struct LimitParams {
  double max_tilt_rad = 0.35;            ///< cone around up that the thrust direction must stay in
  double min_thrust_n = 0.0;
  double max_thrust_n = 0.48;            ///< 4 x 0.12 N
  Eigen::Vector3d goal_min_m{-3.0, -3.0, 0.05};  ///< goals outside this box are rejected
  Eigen::Vector3d goal_max_m{3.0, 3.0, 2.5};
};

/// Where a vehicle's stand holds it: its centre of mass there, as mocap shows the vehicle sitting on it (landing.hpp).
struct Stand {
  std::uint16_t vehicle_id = 1;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
};

struct SafetyParams {
  double max_state_age_s = 0.05;         ///< older (or this far in the future) than now: not flown on; at most 1 s
  double safe_thrust_n = 0.29;           ///< level, below the weight: a slow sink
  double touchdown_delay_s = 0.01;       ///< motors off this long after the predicted touchdown; at most 0.1 s
  double safe_level_s = 3.0;             ///< motors off after this long wherever the vehicle is; at most 10 s
  double impact_g = 2.0;                 ///< the vehicle's acc.z (telemetry) this high in the safe level: it landed, motors off
  /// With acc.z in the vehicle's telemetry (no older than max_state_age_s), the predicted touchdown waits this much
  /// longer for the one the vehicle feels (then only the backup for an impact not felt): dead reckoning misses by some
  /// 30 ms after a second's sink, by more than 0.5 s after a climb on rotors 3 % off the model; at most 3 s.
  double felt_wait_s = 1.0;
  double estop_hold_s = 2.0;             ///< goals stamped sooner after an e-stop cannot release it; at most 60 s
};

/// The estimator's clock against the controller's (pogo/clock/offset), on which the states' age check depends.
struct ClockParams {
  bool require_offset = true;  ///< no take-off until the offset is measured (false: a core driven without one, tests)
  double max_offset_s = 0.02;  ///< no take-off beyond it (or with a round trip twice it); at most 1 s
};

/// Where the service keeps the goals in force so that a restarted controller resumes them. Read by the
/// service main (the core never touches files); kept here so that one loader checks every key of the file.
struct GoalStoreParams {
  std::string path = "auto";       ///< auto: $POGO_STATE_DIR, else /tmp/pogo-state-<uid>, one file per graph
  double resume_within_s = 10.0;   ///< stored goals older than this (the controller was down longer) are not resumed
};

struct Params {
  std::vector<std::uint16_t> vehicle_ids{1};  ///< the vehicles this controller flies; others' goals are refused
  GoalStoreParams goal_store;
  double mass_kg = 0.033;
  double gravity_mps2 = 9.81;
  PositionGains gains;
  control::BounceHoverParams bhc;
  HeadingParams heading;
  LimitParams limits;
  LandParams land;           ///< its stand_m is each vehicle's own, from stands (FlightController)
  std::vector<Stand> stands;  ///< vehicles without one land on the floor, and end on their side
  SafetyParams safety;
  BatteryParams battery;
  TakeoffParams takeoff;
  ClockParams clock;
  void validate() const;
};

Params load_params(const config::ParamFile& file);
/// The stand of `vehicle` in p.stands, if it has one.
std::optional<Eigen::Vector3d> stand_of(const Params& p, std::uint16_t vehicle);

}  // namespace pogo::controller
