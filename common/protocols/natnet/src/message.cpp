#include "pogo/natnet/message.hpp"

#include <algorithm>
#include <string>

#include "payload.hpp"
#include "pogo/protocols/bytes.hpp"

namespace pogo::natnet {

proto::Result<MessageView> split_message(std::span<const std::uint8_t> datagram) {
  proto::ByteReader r(datagram);
  std::uint16_t id = 0;
  std::uint16_t payload_bytes = 0;
  if (!r.le(id) || !r.le(payload_bytes)) {
    return proto::make_error(proto::Errc::kTruncated,
                             "natnet: datagram of " + std::to_string(datagram.size()) + " bytes has no header");
  }
  const std::size_t expected = kHeaderBytes + payload_bytes;
  if (datagram.size() != expected) {
    return proto::make_error(datagram.size() < expected ? proto::Errc::kTruncated : proto::Errc::kOversized,
                             "natnet: header of message " + std::to_string(id) + " says " +
                                 std::to_string(payload_bytes) + " payload bytes, the datagram has " +
                                 std::to_string(datagram.size() - kHeaderBytes));
  }
  return MessageView{id, r.rest()};
}

proto::Result<Bytes> frame_message(MessageId id, std::span<const std::uint8_t> payload) {
  if (payload.size() > kMaxPayloadBytes) {
    return proto::make_error(proto::Errc::kOversized, "natnet: payload of " + std::to_string(payload.size()) +
                                                          " bytes does not fit the 16-bit length");
  }
  proto::ByteWriter header;
  header.le(static_cast<std::uint16_t>(id)).le(static_cast<std::uint16_t>(payload.size()));
  // Allocated once at full size, then filled: GCC 12 warns falsely (-Wstringop-overflow) about
  // growing a 4-byte vector by a range here.
  Bytes out(kHeaderBytes + payload.size());
  std::copy(header.data().begin(), header.data().end(), out.begin());
  std::copy(payload.begin(), payload.end(), out.begin() + static_cast<std::ptrdiff_t>(kHeaderBytes));
  return out;
}

namespace detail {

proto::Result<std::span<const std::uint8_t>> payload_of(std::span<const std::uint8_t> datagram,
                                                        MessageId expected) {
  auto m = split_message(datagram);
  if (!m) return m.error();
  if (m->id != static_cast<std::uint16_t>(expected)) {
    return proto::make_error(proto::Errc::kUnknownType, "natnet: expected message " +
                                                            std::to_string(static_cast<int>(expected)) +
                                                            ", got " + std::to_string(m->id));
  }
  return m->payload;
}

}  // namespace detail
}  // namespace pogo::natnet
