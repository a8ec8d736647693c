#pragma once
// What a client asks before it uses the v2 log and param commands (cflib's protocol-version check):
//   link source (port 15, channel 1) [0] -> "Bitcraze Crazyflie" padded with NULs to 30 bytes (crtpservice.c)
//   platform version (port 13, channel 1) [0] -> [0, i32 protocol version]; [1] -> [1, firmware version text];
//   [2] -> [2, device type name]
// cflib speaks TOC v2 only to protocol version 4 or later.
// And the platform commands (port 13, channel 0; platformservice.c), each answered by the firmware:
//   [0, enable] continuous wave (radio test) -> echoed
//   [1, arm] arm (non-zero) or disarm -> [1, success] (the firmware sets the reply's size to 2, so the is-armed byte
//            it writes after it does not go out; a reply of 3 bytes is read too)
//   [2] crash recovery -> [2, success]
//   [3, success] user notification (an LED sequence) -> an empty packet
// Firmware of protocol version 12 and later also takes arming and recovery on the supervisor port (supervisor.hpp),
// which cflib uses from that version on; before it, cflib arms on this port.

#include <cstdint>
#include <optional>
#include <string>

#include "pogo/crtp/message.hpp"

namespace pogo::crtp {

inline constexpr std::int32_t kTocV2ProtocolVersion = 4;
/// The first protocol version with the supervisor port (port 9) for arming, recovery and the emergency stop.
inline constexpr std::int32_t kSupervisorPortProtocolVersion = 12;
inline constexpr std::size_t kLinkSourceBytes = 30;

struct LinkSourceRequest {
  static constexpr Route kRoute{Port::kLink, 1, std::nullopt, "link source request"};
  std::vector<std::uint8_t> bytes{0};  ///< cflib sends one zero byte; the firmware ignores the payload
  bool operator==(const LinkSourceRequest&) const = default;
};

/// Sent as 30 bytes, the text then NULs; read up to the first NUL.
struct LinkSourceReply {
  static constexpr Route kRoute{Port::kLink, 1, std::nullopt, "link source reply"};
  std::string text = "Bitcraze Crazyflie";
  bool operator==(const LinkSourceReply&) const = default;
};

template <std::uint8_t Command>
struct PlatformVersionRequest {
  static_assert(Command <= 2);
  static constexpr Route kRoute{Port::kPlatform, 1, Command, "platform version request"};
  bool operator==(const PlatformVersionRequest&) const = default;
};
using ProtocolVersionRequest = PlatformVersionRequest<0>;
using FirmwareVersionRequest = PlatformVersionRequest<1>;
using DeviceTypeRequest = PlatformVersionRequest<2>;

struct ProtocolVersionReply {
  static constexpr Route kRoute{Port::kPlatform, 1, 0, "protocol version"};
  std::int32_t version = 0;
  bool operator==(const ProtocolVersionReply&) const = default;
};

struct FirmwareVersionReply {
  static constexpr Route kRoute{Port::kPlatform, 1, 1, "firmware version"};
  std::string text;
  bool operator==(const FirmwareVersionReply&) const = default;
};

struct DeviceTypeReply {
  static constexpr Route kRoute{Port::kPlatform, 1, 2, "device type"};
  std::string text;
  bool operator==(const DeviceTypeReply&) const = default;
};

struct PlatformContinuousWave {
  static constexpr Route kRoute{Port::kPlatform, 0, 0x00, "platform continuous wave"};
  bool enable = false;  ///< any non-zero byte enables
  bool operator==(const PlatformContinuousWave&) const = default;
};

struct PlatformArmRequest {
  static constexpr Route kRoute{Port::kPlatform, 0, 0x01, "platform arm request"};
  bool arm = true;  ///< any non-zero byte arms
  bool operator==(const PlatformArmRequest&) const = default;
};

struct PlatformRecoverRequest {
  static constexpr Route kRoute{Port::kPlatform, 0, 0x02, "platform recover request"};
  bool operator==(const PlatformRecoverRequest&) const = default;
};

struct PlatformUserNotification {
  static constexpr Route kRoute{Port::kPlatform, 0, 0x03, "platform user notification"};
  bool success = true;
  bool operator==(const PlatformUserNotification&) const = default;
};

struct PlatformArmReply {
  static constexpr Route kRoute{Port::kPlatform, 0, 0x01, "platform arm reply"};
  bool success = false;
  std::optional<bool> is_armed;  ///< not sent by the firmware's platform service (its reply is 2 bytes)
  bool operator==(const PlatformArmReply&) const = default;
};

struct PlatformRecoverReply {
  static constexpr Route kRoute{Port::kPlatform, 0, 0x02, "platform recover reply"};
  bool success = false;
  std::optional<bool> recovered;  ///< as is_armed above
  bool operator==(const PlatformRecoverReply&) const = default;
};

/// The empty packet that answers a user notification.
struct PlatformEmptyReply {
  static constexpr Route kRoute{Port::kPlatform, 0, std::nullopt, "platform empty reply"};
  bool operator==(const PlatformEmptyReply&) const = default;
};

}  // namespace pogo::crtp
