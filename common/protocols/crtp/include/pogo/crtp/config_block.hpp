#pragma once
// The Crazyflie's configuration block, at address 0 of its I2C EEPROM (memory type mem_type::kEeprom): the radio
// channel, data rate and address the vehicle listens on after its next boot, and the attitude trims
// (configblockeeprom.c; cflib's I2CElement reads and writes it through the memory subsystem).
//   0  4  magic "0xBC" (30 78 42 43)
//   4  1  version: 0 (16 bytes) or 1 (21 bytes)
//   5  1  radio channel 0..125
//   6  1  data rate: 0 = 250 kbit/s, 1 = 1 Mbit/s, 2 = 2 Mbit/s
//   7  4  pitch trim, float
//  11  4  roll trim, float
//  15  1  version 1: the address's upper byte (bits 39..32); version 0: the checksum
//  16  4  version 1: the address's lower 32 bits
//  20  1  version 1: the checksum
// The checksum is the sum of every byte before it, magic included, modulo 256. Version 0 has no address field: its
// vehicles listen on the default E7E7E7E7E7.

#include <cstdint>
#include <span>
#include <vector>

#include "pogo/protocols/result.hpp"

namespace pogo::crtp {

inline constexpr std::uint32_t kConfigBlockMagic = 0x43427830;  // "0xBC" read little-endian
inline constexpr std::size_t kConfigBlockV0Bytes = 16;
inline constexpr std::size_t kConfigBlockV1Bytes = 21;

struct ConfigBlock {
  std::uint8_t version = 1;
  std::uint8_t radio_channel = 80;     ///< the firmware's defaults (config.h)
  std::uint8_t radio_data_rate = 2;    ///< 2 Mbit/s
  float pitch_trim = 0.0f;
  float roll_trim = 0.0f;
  std::uint64_t radio_address = 0xE7E7E7E7E7;  ///< 40 bits; version 1 only
  bool operator==(const ConfigBlock&) const = default;
};

/// 16 bytes (version 0) or 21 (version 1), checksum last. Fails on a channel above 125, a rate above 2, non-finite
/// trims, an address beyond 40 bits or a version other than 0 and 1.
proto::Result<std::vector<std::uint8_t>> encode_config_block(const ConfigBlock& block);

/// The block at the start of `eeprom` (which may go on past it): fails on a wrong magic, an unknown version, too few
/// bytes, a bad checksum or a field out of its range.
proto::Result<ConfigBlock> decode_config_block(std::span<const std::uint8_t> eeprom);

}  // namespace pogo::crtp
