#pragma once
// What every CRTP message type shares: where it travels (port, channel and, on channels that carry
// several messages, the type byte that opens the payload) and the encode/decode pair.
//
// Encoders reject non-finite inputs and values that do not fit their wire field instead of clamping or
// wrapping them. Decoders are total: a wrong header, length or field value gives an Error, never an
// exception or a read out of bounds.

#include <concepts>
#include <cstdint>
#include <optional>

#include "pogo/crtp/packet.hpp"
#include "pogo/protocols/result.hpp"

namespace pogo::crtp {

struct Route {
  Port port;
  std::uint8_t channel;
  /// The first payload byte when the channel multiplexes several messages; it is not a message field.
  std::optional<std::uint8_t> type;
  const char* name;  ///< for error messages
};

template <class T>
concept Message = requires {
  { T::kRoute } -> std::convertible_to<const Route&>;
};

/// Defined (explicitly instantiated) for every message type in this library.
template <Message T>
proto::Result<Packet> encode(const T& message);

/// Fails unless the packet is exactly one well-formed T.
template <Message T>
proto::Result<T> decode(const Packet& packet);

}  // namespace pogo::crtp
