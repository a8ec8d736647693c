#pragma once
// Supervisor (port 9; crtp_supervisor.c, cflib supervisor.py). Channel 1 carries commands, channel 0
// state queries; every reply repeats the command byte with bit 7 set.

#include <cstdint>

#include "pogo/crtp/message.hpp"

namespace pogo::crtp {

/// `[0x01, arm]`: request arming (true) or disarming.
struct SupervisorArm {
  static constexpr Route kRoute{Port::kSupervisor, 1, 0x01, "supervisor arm"};
  bool arm = true;
  bool operator==(const SupervisorArm&) const = default;
};

/// `[0x02]`: recover from a crash.
struct SupervisorRecover {
  static constexpr Route kRoute{Port::kSupervisor, 1, 0x02, "supervisor recover"};
  bool operator==(const SupervisorRecover&) const = default;
};

/// `[0x03]`: stop the motors and latch (the vehicle must be restarted).
struct EmergencyStop {
  static constexpr Route kRoute{Port::kSupervisor, 1, 0x03, "emergency stop"};
  bool operator==(const EmergencyStop&) const = default;
};

/// `[0x04]`: arms the emergency-stop watchdog on first receipt; from then on it must repeat at least
/// every 1 s or the supervisor stops the motors.
struct EmergencyStopWatchdog {
  static constexpr Route kRoute{Port::kSupervisor, 1, 0x04, "emergency-stop watchdog"};
  bool operator==(const EmergencyStopWatchdog&) const = default;
};

/// Channel 0 queries; each but kStateBitfield asks for one bit of the state bitfield (bit = value - 1).
enum class SupervisorQuery : std::uint8_t {
  kCanBeArmed = 0x01,
  kIsArmed = 0x02,
  kIsAutoArmed = 0x03,
  kCanFly = 0x04,
  kIsFlying = 0x05,
  kIsTumbled = 0x06,
  kIsLocked = 0x07,
  kIsCrashed = 0x08,
  kHlControlActive = 0x09,
  kHlTrajFinished = 0x0A,
  kHlControlDisabled = 0x0B,
  kStateBitfield = 0x0C,
};

bool is_supervisor_query(std::uint8_t code);

/// Bit i of the state bitfield is the answer to SupervisorQuery(i + 1).
constexpr std::uint16_t supervisor_bit(SupervisorQuery q) {
  return static_cast<std::uint16_t>(1u << (static_cast<unsigned>(q) - 1u));
}

/// `[query]` on channel 0.
struct SupervisorInfoRequest {
  static constexpr Route kRoute{Port::kSupervisor, 0, std::nullopt, "supervisor info request"};
  SupervisorQuery query = SupervisorQuery::kStateBitfield;
  bool operator==(const SupervisorInfoRequest&) const = default;
};

/// Downlink, channel 0: `[0x80 | query, uint8 0/1]`, or `[0x8C, uint16 bitfield]` for kStateBitfield.
struct SupervisorInfoReply {
  static constexpr Route kRoute{Port::kSupervisor, 0, std::nullopt, "supervisor info reply"};
  SupervisorQuery query = SupervisorQuery::kStateBitfield;
  std::uint16_t value = 0;  ///< the bitfield, or 0/1 for a single-bit query
  bool operator==(const SupervisorInfoReply&) const = default;
};

/// Downlink, channel 1: `[0x81, success, is_armed]`.
struct SupervisorArmReply {
  static constexpr Route kRoute{Port::kSupervisor, 1, 0x81, "supervisor arm reply"};
  bool success = false;
  bool is_armed = false;
  bool operator==(const SupervisorArmReply&) const = default;
};

/// Downlink, channel 1: `[0x82, success, recovered]` (recovered = no longer crashed).
struct SupervisorRecoverReply {
  static constexpr Route kRoute{Port::kSupervisor, 1, 0x82, "supervisor recover reply"};
  bool success = false;
  bool recovered = false;
  bool operator==(const SupervisorRecoverReply&) const = default;
};

}  // namespace pogo::crtp
