#include "pogo/crtp/codec.hpp"

#include <optional>
#include <string>
#include <utility>

namespace pogo::crtp {

namespace {

bool same_channel(const Route& r, const Packet& p) {
  return static_cast<std::uint8_t>(r.port) == p.port && r.channel == p.channel;
}

/// A typed route claims a packet whose first byte is its type; an untyped one claims its whole channel.
bool claims(const Route& r, const Packet& p, bool typed_pass) {
  if (!same_channel(r, p)) return false;
  if (typed_pass) return r.type && !p.payload.empty() && p.payload[0] == *r.type;
  return !r.type;
}

/// The routes are the single source of truth: decode with the first alternative of V whose route
/// claims the packet, trying typed routes before untyped ones so that, e.g., a Safelink request on
/// port 15 channel 3 is not taken for a malformed null packet. Nothing when no route claims it.
template <class V>
std::optional<proto::Result<V>> dispatch(const Packet& p) {
  std::optional<proto::Result<V>> out;
  auto attempt = [&]<class T>(bool typed_pass) {
    if constexpr (Message<T>) {
      if (out || !claims(T::kRoute, p, typed_pass)) return;
      auto decoded = decode<T>(p);
      if (decoded) {
        out.emplace(V{std::move(decoded).value()});
      } else {
        out.emplace(decoded.error());
      }
    }
  };
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (attempt.template operator()<std::variant_alternative_t<I, V>>(true), ...);
    (attempt.template operator()<std::variant_alternative_t<I, V>>(false), ...);
  }(std::make_index_sequence<std::variant_size_v<V>>{});
  return out;
}

template <class V>
bool channel_modelled(const Packet& p) {
  return [&]<std::size_t... I>(std::index_sequence<I...>) {
    return (... || [&]<class T>() {
      if constexpr (Message<T>) {
        return same_channel(T::kRoute, p);
      } else {
        return false;
      }
    }.template operator()<std::variant_alternative_t<I, V>>());
  }(std::make_index_sequence<std::variant_size_v<V>>{});
}

std::optional<proto::Error> check_header(const Packet& p) {
  if (p.port > 15 || p.channel > 3) {
    return proto::make_error(proto::Errc::kBadValue, "CRTP port " + std::to_string(p.port) + " channel " +
                                                         std::to_string(p.channel) + " does not exist");
  }
  if (p.payload.size() > kMaxPayload) {
    return proto::make_error(proto::Errc::kOversized,
                             "CRTP payload of " + std::to_string(p.payload.size()) + " bytes > 30");
  }
  return std::nullopt;
}

proto::Error unknown(const char* direction, const Packet& p) {
  std::string what = std::string("no ") + direction + " message on port " + std::to_string(p.port) + " channel " +
                     std::to_string(p.channel);
  if (!p.payload.empty()) what += " with type byte " + std::to_string(p.payload[0]);
  return proto::make_error(proto::Errc::kUnknownType, what);
}

}  // namespace

proto::Result<Packet> encode(const UnknownPacket& message) {
  if (auto bad = check_header(message.packet)) return *bad;
  return message.packet;
}

proto::Result<Uplink> decode_uplink(const Packet& packet) {
  if (auto bad = check_header(packet)) return *bad;
  if (auto decoded = dispatch<Uplink>(packet)) return std::move(*decoded);
  return unknown("uplink", packet);
}

proto::Result<Downlink> decode_downlink(const Packet& packet) {
  if (auto bad = check_header(packet)) return *bad;
  if (auto decoded = dispatch<Downlink>(packet)) return std::move(*decoded);
  if (channel_modelled<Downlink>(packet)) return unknown("downlink", packet);
  return Downlink{UnknownPacket{packet}};
}

proto::Result<Packet> encode_uplink(const Uplink& message) {
  return std::visit([](const auto& m) { return encode(m); }, message);
}

proto::Result<Packet> encode_downlink(const Downlink& message) {
  return std::visit([](const auto& m) { return encode(m); }, message);
}

}  // namespace pogo::crtp
