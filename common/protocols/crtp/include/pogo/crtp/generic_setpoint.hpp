#pragma once
// Generic commander setpoints (port 7, channel 0, type byte first; crtp_commander_generic.c) and the
// notify-setpoint-stop meta command (port 7, channel 1).

#include <array>
#include <cstdint>

#include "pogo/crtp/message.hpp"
#include "pogo/crtp/quaternion.hpp"

namespace pogo::crtp {

using Vec3f = std::array<float, 3>;

/// Type 0, no data: motors off (the vehicle falls).
struct StopSetpoint {
  static constexpr Route kRoute{Port::kGenericSetpoint, 0, 0, "stop setpoint"};
  bool operator==(const StopSetpoint&) const = default;
};

/// Type 8 `<ffff`: world-frame velocity.
struct VelocityWorldSetpoint {
  static constexpr Route kRoute{Port::kGenericSetpoint, 0, 8, "velocity-world setpoint"};
  float vx_mps = 0;
  float vy_mps = 0;
  float vz_mps = 0;
  float yaw_rate_dps = 0;
  bool operator==(const VelocityWorldSetpoint&) const = default;
};

/// Type 9 `<ffff`: attitude with an absolute height.
struct ZDistanceSetpoint {
  static constexpr Route kRoute{Port::kGenericSetpoint, 0, 9, "z-distance setpoint"};
  float roll_deg = 0;
  float pitch_deg = 0;
  float yaw_rate_dps = 0;
  float z_m = 0;
  bool operator==(const ZDistanceSetpoint&) const = default;
};

/// Type 10 `<ffff`: body-frame horizontal velocity with an absolute height.
struct HoverSetpoint {
  static constexpr Route kRoute{Port::kGenericSetpoint, 0, 10, "hover setpoint"};
  float vx_body_mps = 0;
  float vy_body_mps = 0;
  float yaw_rate_dps = 0;
  float z_m = 0;
  bool operator==(const HoverSetpoint&) const = default;
};

/// Type 6 `<hhhhhhhhhIhhh`: int16 mm, mm/s, mm/s^2, the compressed attitude, int16 mrad/s body rates.
/// Fields are SI here and rounded to the nearest wire unit, so each is limited to +-32.767 of its unit
/// (m, m/s, m/s^2, rad/s); larger values are rejected, not clamped.
struct FullStateSetpoint {
  static constexpr Route kRoute{Port::kGenericSetpoint, 0, 6, "full-state setpoint"};
  Vec3f position_m{};
  Vec3f velocity_mps{};
  Vec3f acceleration_mps2{};
  Quaternion attitude{};
  Vec3f rate_radps{};  ///< roll, pitch, yaw rate
  bool operator==(const FullStateSetpoint&) const = default;
};

/// Type 7 `<ffff`: absolute position and yaw.
struct PositionSetpoint {
  static constexpr Route kRoute{Port::kGenericSetpoint, 0, 7, "position setpoint"};
  float x_m = 0;
  float y_m = 0;
  float z_m = 0;
  float yaw_deg = 0;
  bool operator==(const PositionSetpoint&) const = default;
};

/// Port 7 channel 1, meta command 0, `<I`: hands control back to the high-level commander. Current
/// firmware ignores the time (a leftover of an older design); cflib sends 0 by default.
struct NotifySetpointStop {
  static constexpr Route kRoute{Port::kGenericSetpoint, 1, 0, "notify-setpoint-stop"};
  std::uint32_t remain_valid_ms = 0;
  bool operator==(const NotifySetpointStop&) const = default;
};

}  // namespace pogo::crtp
