#include "pogo/crtp/packet.hpp"

#include <string>

namespace pogo::crtp {

std::uint8_t header_byte(std::uint8_t port, std::uint8_t channel) {
  return static_cast<std::uint8_t>(((port & 0x0F) << 4) | 0x0C | (channel & 0x03));
}

proto::Result<std::vector<std::uint8_t>> serialize(const Packet& p) {
  if (p.port > 15) return proto::make_error(proto::Errc::kOutOfRange, "CRTP port " + std::to_string(p.port) + " > 15");
  if (p.channel > 3) return proto::make_error(proto::Errc::kOutOfRange, "CRTP channel " + std::to_string(p.channel) + " > 3");
  if (p.payload.size() > kMaxPayload) {
    return proto::make_error(proto::Errc::kOversized, "CRTP payload of " + std::to_string(p.payload.size()) + " bytes > 30");
  }
  std::vector<std::uint8_t> out;
  out.reserve(1 + p.payload.size());
  out.push_back(header_byte(p.port, p.channel));
  out.insert(out.end(), p.payload.begin(), p.payload.end());
  return out;
}

proto::Result<Packet> parse(std::span<const std::uint8_t> bytes) {
  if (bytes.empty()) return proto::make_error(proto::Errc::kTruncated, "empty CRTP packet");
  if (bytes.size() > 1 + kMaxPayload) {
    return proto::make_error(proto::Errc::kOversized, "CRTP packet of " + std::to_string(bytes.size()) + " bytes > 31");
  }
  Packet p;
  p.port = static_cast<std::uint8_t>(bytes[0] >> 4);
  p.channel = static_cast<std::uint8_t>(bytes[0] & 0x03);
  p.payload.assign(bytes.begin() + 1, bytes.end());
  return p;
}

Packet null_packet() { return Packet{15, 3, {}}; }

bool is_null(const Packet& p) { return p.port == 15 && p.channel == 3 && p.payload.empty(); }

}  // namespace pogo::crtp
