#include "pogo/link/udp_link.hpp"

namespace pogo::link {

proto::Result<std::unique_ptr<UdpLink>> UdpLink::open(const UdpUri& uri) {
  const auto target = proto::parse_ipv4(uri.host);
  if (!target) return target.error();
  // Bind on loopback when the peer is local, so the link never listens on another interface.
  const bool local = (*target >> 24) == 127;
  auto socket = proto::UdpSocket::bind(local ? "127.0.0.1" : "0.0.0.0", 0);
  if (!socket) return socket.error();
  return std::unique_ptr<UdpLink>(new UdpLink(uri, std::move(*socket)));
}

proto::Status UdpLink::send(const crtp::Packet& packet) {
  const auto bytes = crtp::serialize(packet);
  if (!bytes) return bytes.error();
  if (auto s = socket_.send_to(*bytes, proto::Endpoint{uri_.host, uri_.port}); !s) return s;
  ++stats_.sent;
  return proto::ok_status();
}

proto::Result<std::optional<crtp::Packet>> UdpLink::receive(int timeout_ms) {
  auto d = socket_.receive(timeout_ms);
  if (!d) {
    if (d.error().code == proto::Errc::kTimeout) return std::optional<crtp::Packet>{};
    return d.error();
  }
  const auto peer = proto::parse_ipv4(uri_.host);
  const auto from = proto::parse_ipv4(d->from.host);
  if (!peer || !from || *peer != *from || d->from.port != uri_.port) {
    ++foreign_;
    return std::optional<crtp::Packet>{};
  }
  auto p = crtp::parse(d->bytes);
  if (!p) return p.error();
  ++stats_.received;
  return std::optional<crtp::Packet>{std::move(*p)};
}

}  // namespace pogo::link
