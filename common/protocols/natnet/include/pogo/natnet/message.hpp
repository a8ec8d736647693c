#pragma once
// The NatNet message envelope: uint16 message id, uint16 payload byte count, payload. One UDP datagram
// carries exactly one message, so a payload count that disagrees with the datagram size is an error.

#include <cstdint>
#include <span>
#include <vector>

#include "pogo/protocols/result.hpp"

namespace pogo::natnet {

using Bytes = std::vector<std::uint8_t>;

inline constexpr std::uint16_t kDefaultCommandPort = 1510;
inline constexpr std::uint16_t kDefaultDataPort = 1511;
inline constexpr const char* kDefaultMulticastGroup = "239.255.42.99";

inline constexpr std::size_t kHeaderBytes = 4;
inline constexpr std::size_t kMaxPayloadBytes = 0xFFFF;
/// Names travel as char[256] or as C strings Motive limits to the same 256 bytes with the NUL.
inline constexpr std::size_t kMaxNameLength = 255;

enum class MessageId : std::uint16_t {
  kConnect = 0,
  kServerInfo = 1,
  kRequest = 2,
  kResponse = 3,
  kRequestModelDef = 4,
  kModelDef = 5,
  kRequestFrameOfData = 6,
  kFrameOfData = 7,
  kMessageString = 8,
  kDisconnect = 9,
  kKeepAlive = 10,
  kUnrecognizedRequest = 100,
};

struct MessageView {
  std::uint16_t id = 0;  ///< raw, so ids this module does not know can still be answered
  std::span<const std::uint8_t> payload;
};

/// Splits a datagram into id and payload; fails unless the datagram is exactly header + payload.
proto::Result<MessageView> split_message(std::span<const std::uint8_t> datagram);

/// Header + payload; fails (kOversized) on a payload over 65535 bytes.
proto::Result<Bytes> frame_message(MessageId id, std::span<const std::uint8_t> payload);

}  // namespace pogo::natnet
