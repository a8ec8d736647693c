#pragma once
// One VRPN connection over TCP after the cookie exchange: framed messages in and out. Both the tracker
// client and the test server speak through it; it knows nothing of trackers.

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "pogo/protocols/sockets.hpp"
#include "pogo/vrpn/framer.hpp"
#include "pogo/vrpn/wire.hpp"

namespace pogo::vrpn {

class Connection {
 public:
  /// Sends our cookie (log mode 0: we never ask the peer to log) and checks the peer's. VRPN's client
  /// and server both send first and then read, so neither waits on the other.
  static Result<Connection> handshake(proto::TcpStream stream, int timeout_ms);

  const Cookie& peer_cookie() const { return peer_; }

  /// Frames one message, numbering it in the header padding as VRPN does.
  Status send(const MessageView& m);
  Status describe_sender(std::int32_t id, std::string_view name, TimeVal time);
  Status describe_type(std::int32_t id, std::string_view name, TimeVal time);

  /// Waits up to timeout_ms for data, reads what has arrived (bounded per call) and returns the
  /// complete messages, possibly none. A peer that is gone is kClosed; a corrupt stream is the decode
  /// error. Messages that arrived before the failure are returned first; the failure comes on the next
  /// call and on every call after it.
  Result<std::vector<Message>> receive(int timeout_ms);

  /// Marks the connection unusable, e.g. after a malformed system message; receive() and send() then
  /// return this error.
  void abort(Error e);
  bool failed() const { return error_.has_value(); }

 private:
  Connection(proto::TcpStream stream, Cookie peer) : stream_(std::move(stream)), peer_(peer) {}
  Status send_framed(const Result<std::vector<std::uint8_t>>& framed);

  proto::TcpStream stream_;
  Cookie peer_;
  Framer framer_;
  std::uint32_t sequence_ = 0;
  std::optional<Error> error_;
};

}  // namespace pogo::vrpn
