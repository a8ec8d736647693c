#pragma once
// Link-layer services on port 15: the null packet, echo, the Safelink handshake, and the status the
// Crazyflie's radio chip (nRF51, crazyflie2-nrf-firmware esb.c) puts in an otherwise empty ACK.

#include <cstdint>
#include <optional>
#include <vector>

#include "pogo/crtp/message.hpp"

namespace pogo::crtp {

/// `[0xFF]`: channel 3 with no payload. An idle radio host sends it only to collect the ACK, the sole
/// way data comes down.
struct NullPacket {
  static constexpr Route kRoute{Port::kLink, 3, std::nullopt, "null packet"};
  bool operator==(const NullPacket&) const = default;
};

/// Channel 0, any payload up to 30 bytes; the firmware sends the same packet back (cflib measures
/// latency with it).
struct LinkEcho {
  static constexpr Route kRoute{Port::kLink, 0, std::nullopt, "link echo"};
  std::vector<std::uint8_t> data;
  bool operator==(const LinkEcho&) const = default;
};

/// `[0xFF, 0x05, enable]`; the radio chip answers with the same bytes. Once enabled, header bits 3 and 2
/// are the uplink and downlink toggles, which the link layer handles (Packet does not keep them).
struct SafelinkRequest {
  static constexpr Route kRoute{Port::kLink, 3, 0x05, "safelink request"};
  bool enable = true;
  bool operator==(const SafelinkRequest&) const = default;
};

/// Downlink, channel 3: the ACK the radio chip sends when it has nothing queued. Plain firmware sends
/// the header alone (both fields empty). Built with RSSI_ACK_PACKET it appends `[0x01, rssi]`, the
/// RSSISAMPLE register (signal strength of the host's packet, as -dBm), which cflib reports as
/// "uplink_rssi"; built with RSSI_VBAT_ACK_PACKET it then appends `[0x02, uint32 battery mV]`.
struct RadioLinkStatus {
  static constexpr Route kRoute{Port::kLink, 3, std::nullopt, "radio link status"};
  std::optional<int> uplink_rssi_dbm;   ///< -255..0
  std::optional<std::uint32_t> battery_mv;
  bool operator==(const RadioLinkStatus&) const = default;
};

inline constexpr std::uint8_t kLinkStatusRssiTag = 0x01;
inline constexpr std::uint8_t kLinkStatusBatteryTag = 0x02;

}  // namespace pogo::crtp
