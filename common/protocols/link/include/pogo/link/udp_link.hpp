#pragma once
// udp://HOST:PORT: one datagram per CRTP packet, the software-in-the-loop convention. UDP has no
// acknowledgement, so `acked` and `retries` stay 0; datagrams from anyone but the peer are dropped.

#include "pogo/link/link.hpp"
#include "pogo/link/uri.hpp"
#include "pogo/protocols/sockets.hpp"

namespace pogo::link {

class UdpLink final : public Link {
 public:
  static proto::Result<std::unique_ptr<UdpLink>> open(const UdpUri& uri);

  proto::Status send(const crtp::Packet& packet) override;
  proto::Result<std::optional<crtp::Packet>> receive(int timeout_ms) override;
  proto::Status idle(double) override { return proto::ok_status(); }
  LinkStats stats() const override { return stats_; }
  std::string uri() const override { return to_string(Uri{uri_}); }
  std::uint64_t foreign_datagrams() const { return foreign_; }

 private:
  UdpLink(UdpUri uri, proto::UdpSocket socket) : uri_(std::move(uri)), socket_(std::move(socket)) {}
  UdpUri uri_;
  proto::UdpSocket socket_;
  LinkStats stats_;
  std::uint64_t foreign_ = 0;
};

}  // namespace pogo::link
