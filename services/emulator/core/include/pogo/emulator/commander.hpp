#pragma once
// The firmware commander for the emulated Crazyflie (commander.c, crtp_commander_rpyt.c, crtp_commander_generic.c),
// reduced to what the stack streams: legacy RPYT setpoints and the generic stop.
//
// - Setpoints are stamped when they arrive; a tick flies the newest one. The firmware's watchdog on their age is the
//   supervisor's (supervisor.hpp: a level-out after 500 ms and the lock after 2 s in flight), not the commander's.
// - The thrust lock: legacy thrust is ignored from start-up until one setpoint with thrust 0 arrives. The lock closes
//   again only while the commander's priority is "disabled", which the current firmware sets at boot alone: once
//   opened it stays open until the next power cycle.
// - The generic stop setpoint is a fresh setpoint with zero thrust: motors off, the supervisor's watchdog fed.
// - Notify-setpoint-stop relaxes the priority to the lowest one, so the next setpoint from any source takes over;
//   the high-level commander is not emulated, so the last setpoint simply ages.
// - Range checks the firmware does not have: a non-finite value, |roll| or |pitch| >= 90 deg (past it ZYX angles no
//   longer describe a tilt) or |yaw rate| > 2000 deg/s (the gyro's full scale) rejects the whole setpoint, which then
//   neither moves the vehicle nor feeds the watchdog.

#include <cstdint>
#include <optional>

#include "pogo/crtp/commander.hpp"
#include "pogo/emulator/attitude_controller.hpp"
#include "pogo/graph/samples.hpp"

namespace pogo::emulator {

using graph::StampNs;

class Commander {
 public:
  /// False (and nothing changes) when the setpoint fails the range checks.
  bool rpyt(const crtp::RpytSetpoint& setpoint, StampNs t_ns);
  void stop(StampNs t_ns);
  void notify_stop();

  /// The newest setpoint (level with no thrust before the first one).
  const AttitudeCommand& setpoint() const { return setpoint_; }
  /// When the newest setpoint arrived; none since boot.
  std::optional<StampNs> stamp_ns() const { return stamp_ns_; }
  bool thrust_locked() const { return lock_.locked(); }

 private:
  enum class Priority : std::uint8_t { kDisabled, kLowest, kCrtp };

  crtp::ThrustLock lock_;
  Priority priority_ = Priority::kDisabled;
  std::optional<StampNs> stamp_ns_;
  AttitudeCommand setpoint_;
};

}  // namespace pogo::emulator
