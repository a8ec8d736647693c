#pragma once
// The memory subsystem (port 4) as the Crazyflie firmware speaks it (crtp_mem.c, mem.c) and cflib's Memory class
// reads it:
//   info  (channel 0) [1] -> [1, u8 count]
//                     [2, u8 id] -> [2, id, u8 type, u32 size, serial (8 bytes; 12 from the firmware of 12/2025)];
//                                   an id with no memory gets [2, id] alone
//   read  (channel 1) [u8 id, u32 address, u8 length] -> [id, address, status, data]; status 0 carries `length` bytes,
//                     EIO (5) none
//   write (channel 2) [u8 id, u32 address, data] -> [id, address, status]
// Memories are numbered 0..count-1 in the order the firmware registered them. cflib reads in chunks of 20 bytes and
// writes in chunks of 25; the packet bounds them at 24 and 25.

#include <cstdint>
#include <optional>
#include <vector>

#include "pogo/crtp/message.hpp"

namespace pogo::crtp {

/// The type byte of a memory's details (mem.h MEM_TYPE_*, cflib MemoryElement.TYPE_*).
namespace mem_type {
inline constexpr std::uint8_t kEeprom = 0x00;  ///< the I2C EEPROM holding the radio configuration block
inline constexpr std::uint8_t kOneWire = 0x01;  ///< a deck's 1-wire memory
inline constexpr std::uint8_t kLed12 = 0x10;
inline constexpr std::uint8_t kLoco = 0x11;
inline constexpr std::uint8_t kTrajectory = 0x12;  ///< the high-level commander's trajectory RAM
inline constexpr std::uint8_t kLoco2 = 0x13;
inline constexpr std::uint8_t kLighthouse = 0x14;
inline constexpr std::uint8_t kTester = 0x15;  ///< the memory tester: reads give address & 0xFF, writes are checked
inline constexpr std::uint8_t kUsd = 0x16;
inline constexpr std::uint8_t kLedTiming = 0x17;
inline constexpr std::uint8_t kApp = 0x18;
inline constexpr std::uint8_t kDeckMemory = 0x19;  ///< the decks' memories behind one info section
}  // namespace mem_type

inline constexpr std::uint8_t kMemCount = 1;
inline constexpr std::uint8_t kMemDetails = 2;
inline constexpr std::size_t kMemMaxRead = 24;   ///< 30 bytes less the reply's 6-byte head
inline constexpr std::size_t kMemMaxWrite = 25;  ///< 30 bytes less the request's 5-byte head
inline constexpr std::uint8_t kMemStatusIo = 5;  ///< EIO: the memory refused the read or write

struct MemCountRequest {
  static constexpr Route kRoute{Port::kMem, 0, kMemCount, "memory count request"};
  bool operator==(const MemCountRequest&) const = default;
};

struct MemCountReply {
  static constexpr Route kRoute{Port::kMem, 0, kMemCount, "memory count"};
  std::uint8_t count = 0;
  bool operator==(const MemCountReply&) const = default;
};

struct MemDetailsRequest {
  static constexpr Route kRoute{Port::kMem, 0, kMemDetails, "memory details request"};
  std::uint8_t id = 0;
  bool operator==(const MemDetailsRequest&) const = default;
};

struct MemDetails {
  std::uint8_t type = 0;
  std::uint32_t size = 0;              ///< bytes
  std::vector<std::uint8_t> serial = std::vector<std::uint8_t>(8);  ///< 8 or 12 bytes; zero but for 1-wire memories
  bool operator==(const MemDetails&) const = default;
};

struct MemDetailsReply {
  static constexpr Route kRoute{Port::kMem, 0, kMemDetails, "memory details"};
  std::uint8_t id = 0;
  std::optional<MemDetails> details;  ///< none: no memory has this id
  bool operator==(const MemDetailsReply&) const = default;
};

struct MemReadRequest {
  static constexpr Route kRoute{Port::kMem, 1, std::nullopt, "memory read request"};
  std::uint8_t id = 0;
  std::uint32_t address = 0;
  std::uint8_t length = 0;  ///< 0..kMemMaxRead
  bool operator==(const MemReadRequest&) const = default;
};

struct MemReadReply {
  static constexpr Route kRoute{Port::kMem, 1, std::nullopt, "memory read reply"};
  std::uint8_t id = 0;
  std::uint32_t address = 0;
  std::uint8_t status = 0;          ///< 0, or kMemStatusIo (then no data)
  std::vector<std::uint8_t> data;   ///< at most kMemMaxRead
  bool operator==(const MemReadReply&) const = default;
};

struct MemWriteRequest {
  static constexpr Route kRoute{Port::kMem, 2, std::nullopt, "memory write request"};
  std::uint8_t id = 0;
  std::uint32_t address = 0;
  std::vector<std::uint8_t> data;  ///< 1..kMemMaxWrite
  bool operator==(const MemWriteRequest&) const = default;
};

struct MemWriteReply {
  static constexpr Route kRoute{Port::kMem, 2, std::nullopt, "memory write reply"};
  std::uint8_t id = 0;
  std::uint32_t address = 0;
  std::uint8_t status = 0;
  bool operator==(const MemWriteReply&) const = default;
};

}  // namespace pogo::crtp
