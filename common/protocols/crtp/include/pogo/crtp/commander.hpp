#pragma once
// The legacy roll/pitch/yaw-rate/thrust setpoint (port 3, channel 0), which the lab setup streams, and
// the firmware's thrust lock (crtp_commander_rpyt.c).

#include <cstdint>

#include "pogo/crtp/message.hpp"

namespace pogo::crtp {

/// Wire layout `<fffH`: roll deg, -pitch deg, yaw rate deg/s, thrust uint16.
struct RpytSetpoint {
  static constexpr Route kRoute{Port::kCommander, 0, std::nullopt, "RPYT setpoint"};

  float roll_deg = 0;
  /// In the host's convention (cflib send_setpoint). The wire carries -pitch_deg, and the firmware uses
  /// that negated value as its attitude setpoint.
  float pitch_deg = 0;
  float yaw_rate_dps = 0;
  /// Firmware thrust units, 0..kRpytMaxThrust on encode, sent as a whole number. A decoded value may
  /// be up to 65535: the wire allows it and the firmware caps it (see ThrustLock).
  float thrust = 0;

  bool operator==(const RpytSetpoint&) const = default;
};

inline constexpr float kRpytMaxThrust = 60000;
/// Below this the firmware commands no thrust at all.
inline constexpr float kRpytMinThrust = 1000;

/// The firmware's rule for legacy setpoints, as a pure state machine for the emulator: thrust stays at
/// 0 from start-up until one setpoint with thrust exactly 0 arrives, so a host that connects with the
/// stick up cannot launch the vehicle. The commander re-locks whenever its priority drops to "disabled"
/// (at start-up and when the setpoint watchdog stops the motors); call relock() then.
class ThrustLock {
 public:
  /// The thrust the firmware applies for one decoded setpoint: 0 while locked or below
  /// kRpytMinThrust, else the thrust capped at kRpytMaxThrust.
  std::uint16_t apply(float thrust);
  void relock() { locked_ = true; }
  bool locked() const { return locked_; }

 private:
  bool locked_ = true;
};

}  // namespace pogo::crtp
