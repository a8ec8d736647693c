#pragma once
// The samples the service cores consume and produce. They mirror the IDL topics in idl/ field for
// field, but are plain C++ so that cores never link Fast DDS; each service main converts.
//
// Time: every stamp is nanoseconds on the graph's clock (CLOCK_REALTIME of the host, so that processes
// and recordings agree). A core never reads a clock: it is handed stamps. Every sample carries its own
// stamp and the stamp (and frame number) of the mocap frame it derives from, for latency tracing.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>

#include "pogo/control/bounce_hover_logic.hpp"

namespace pogo::graph {

using VehicleId = std::uint16_t;
using StampNs = std::int64_t;

/// Where a sample comes from in time.
struct Provenance {
  StampNs stamp_ns = 0;        ///< when this sample was made
  StampNs mocap_stamp_ns = 0;  ///< when the mocap frame it derives from arrived at the mocap bridge
  std::uint32_t mocap_frame = 0;
  StampNs trigger_stamp_ns = 0;  ///< the input sample whose arrival made this one; 0: made by a watchdog
};

/// One rigid body of one mocap frame, in the Z-up world frame.
struct Pose {
  VehicleId vehicle_id = 0;
  Provenance time;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();  ///< body to world
  double mean_error_m = 0.0;
  bool tracking_valid = false;  ///< false: the mocap lost the body; position and attitude are stale
};

enum class StateValidity : std::uint8_t {
  kValid = 0,       ///< updated from a fresh pose
  kPredicting = 1,  ///< tracking lost: predicted for at most the configured time
  kInvalid = 2,     ///< do not fly on this
};

struct State {
  VehicleId vehicle_id = 0;
  Provenance time;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();           ///< world frame
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();     ///< body to world
  Eigen::Vector3d angular_velocity_radps = Eigen::Vector3d::Zero(); ///< body frame
  StateValidity validity = StateValidity::kInvalid;
};

enum class CommandKind : std::uint8_t {
  kFly = 0,            ///< track the attitude and thrust below
  kSafeLevel = 1,      ///< stale or invalid state: level attitude, low thrust
  kStop = 2,           ///< motors off (stop setpoint)
  kEmergencyStop = 3,  ///< latched emergency stop through the supervisor
};

/// What the off-board controller asks of the vehicle: the legacy roll/pitch/yaw-rate/thrust interface.
struct Command {
  VehicleId vehicle_id = 0;
  Provenance time;
  CommandKind kind = CommandKind::kStop;
  double thrust_n = 0.0;        ///< collective thrust
  double roll_rad = 0.0;        ///< attitude setpoint, ZYX Euler angles of R_d
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;         ///< the heading the yaw rate steers to (for logs)
  double yaw_rate_radps = 0.0;
  control::Phase phase = control::Phase::kHover;
  StampNs goal_stamp_ns = 0;  ///< the goal in force when this command was made; 0: none yet
};

enum class GoalMode : std::uint8_t {
  kHover = 0,
  kBounce = 1,
  kLand = 2,
  kEmergencyStop = 3,
};

/// The name the tools use for a mode (pogo goal --mode NAME).
inline const char* goal_mode_name(GoalMode m) {
  switch (m) {
    case GoalMode::kHover: return "hover";
    case GoalMode::kBounce: return "bounce";
    case GoalMode::kLand: return "land";
    case GoalMode::kEmergencyStop: return "estop";
  }
  return "unknown";
}

enum class GoalOrigin : std::uint8_t {
  kRequested = 0,  ///< a client asked for it
  kRestored = 1,   ///< the goal in force before the controller service restarted
};

struct Goal {
  VehicleId vehicle_id = 0;
  StampNs stamp_ns = 0;                                  ///< when the requester made it; names the goal
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  ///< r_d
  double yaw_rad = 0.0;                                  ///< psi_d
  GoalMode mode = GoalMode::kHover;
  std::uint64_t request_id = 0;                          ///< the request that set it
  std::string requester;                                 ///< who asked (for logs and replies)
  GoalOrigin origin = GoalOrigin::kRequested;
};

}  // namespace pogo::graph
