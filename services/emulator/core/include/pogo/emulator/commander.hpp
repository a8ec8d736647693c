#pragma once
// The firmware commander for the emulated Crazyflie (commander.c, crtp_commander_rpyt.c,
// crtp_commander_generic.c), reduced to what the stack streams: legacy RPYT setpoints.
//
// - Setpoints are stamped when they arrive; a tick reads the newest one through the watchdog:
//   older than 500 ms it is levelled (roll = pitch = yaw rate = 0, thrust kept) and the priority drops
//   to "disabled"; older than 2 s the motors stop.
// - The thrust lock: legacy thrust is ignored from start-up until one setpoint with thrust 0 arrives,
//   and the lock closes again whenever a setpoint arrives while the priority is "disabled" (that is,
//   after a watchdog level-out), as crtp_commander_rpyt.c does.
// - The generic stop setpoint is a fresh setpoint with zero thrust: motors off, the watchdog fed.
// - Notify-setpoint-stop relaxes the priority to the lowest one, so the next setpoint from any source
//   takes over; the high-level commander is not emulated (always idle), so the last setpoint simply
//   ages through the watchdog.
// - Range checks the firmware does not have: a non-finite value, |roll| or |pitch| >= 90 deg (past it
//   ZYX angles no longer describe a tilt) or |yaw rate| > 2000 deg/s (the gyro's full scale) rejects
//   the whole setpoint, which then neither moves the vehicle nor feeds the watchdog.

#include <cstdint>
#include <optional>

#include "pogo/crtp/commander.hpp"
#include "pogo/emulator/attitude_controller.hpp"
#include "pogo/graph/samples.hpp"

namespace pogo::emulator {

using graph::StampNs;

inline constexpr StampNs kLevelAfterNs = 500'000'000;
inline constexpr StampNs kStopAfterNs = 2'000'000'000;

enum class WatchdogState : std::uint8_t {
  kNoSetpoint,  ///< nothing received since start-up: motors off
  kFresh,
  kLevelling,   ///< older than 500 ms
  kStopped,     ///< older than 2 s: motors off
};

class Commander {
 public:
  /// False (and nothing changes) when the setpoint fails the range checks.
  bool rpyt(const crtp::RpytSetpoint& setpoint, StampNs t_ns);
  void stop(StampNs t_ns);
  void notify_stop();

  /// The command for a stabilizer tick at now_ns (drops the priority once the watchdog levels out).
  AttitudeCommand command(StampNs now_ns);
  WatchdogState watchdog(StampNs now_ns) const;
  bool thrust_locked() const { return lock_.locked(); }

 private:
  enum class Priority : std::uint8_t { kDisabled, kLowest, kCrtp };

  crtp::ThrustLock lock_;
  Priority priority_ = Priority::kDisabled;
  std::optional<StampNs> stamp_ns_;
  AttitudeCommand setpoint_;
};

}  // namespace pogo::emulator
