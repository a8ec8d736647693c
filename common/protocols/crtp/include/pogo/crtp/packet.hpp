#pragma once
// A CRTP packet: one header byte (port in bits 7..4, link bits 3..2, channel in bits 1..0) and at most
// 30 bytes of payload. This is the unit every link carries.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "pogo/protocols/result.hpp"

namespace pogo::crtp {

inline constexpr std::size_t kMaxPayload = 30;

enum class Port : std::uint8_t {
  kConsole = 0,
  kParam = 2,
  kCommander = 3,
  kMem = 4,
  kLog = 5,
  kLocalization = 6,
  kGenericSetpoint = 7,
  kHighLevelCommander = 8,
  kSupervisor = 9,
  kPlatform = 13,
  kLink = 15,
};

struct Packet {
  std::uint8_t port = 0;     ///< 0..15
  std::uint8_t channel = 0;  ///< 0..3
  std::vector<std::uint8_t> payload;

  bool operator==(const Packet&) const = default;
};

/// header = (port << 4) | 0x0C | channel; the two link bits are set as the firmware expects.
std::uint8_t header_byte(std::uint8_t port, std::uint8_t channel);

/// The bytes on the wire: header then payload. Fails on port > 15, channel > 3 or payload > 30.
proto::Result<std::vector<std::uint8_t>> serialize(const Packet& p);

/// Parses header + payload; fails on an empty buffer or more than 31 bytes.
proto::Result<Packet> parse(std::span<const std::uint8_t> bytes);

/// The null packet [0xFF] (port 15, channel 3) an idle radio host sends to poll for downlink data.
Packet null_packet();
bool is_null(const Packet& p);

}  // namespace pogo::crtp
