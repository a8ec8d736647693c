#pragma once
// Cuts a VRPN TCP byte stream (after the cookies) into messages. Chunks may split messages anywhere,
// down to one byte at a time.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "pogo/vrpn/wire.hpp"

namespace pogo::vrpn {

class Framer {
 public:
  explicit Framer(std::size_t max_message_bytes = kMaxMessageBytes) : max_message_bytes_(max_message_bytes) {}

  /// Appends the next chunk of the stream. Memory held is what was fed and not yet taken by next(); a
  /// length field never sizes an allocation. Ignored once the stream is corrupt.
  void feed(std::span<const std::uint8_t> chunk);

  /// The next complete message, or std::nullopt while it is incomplete. A bad header is an Error and
  /// stays one: VRPN has no marker to resynchronise on, so the connection has to be dropped.
  Result<std::optional<Message>> next();

  std::size_t buffered_bytes() const { return buf_.size() - start_; }
  bool failed() const { return error_.has_value(); }

 private:
  std::size_t max_message_bytes_;
  std::vector<std::uint8_t> buf_;
  std::size_t start_ = 0;  ///< first byte not yet taken
  std::optional<Error> error_;
};

}  // namespace pogo::vrpn
