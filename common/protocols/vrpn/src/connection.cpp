#include "pogo/vrpn/connection.hpp"

#include <array>

namespace pogo::vrpn {

namespace {

constexpr std::size_t kChunkBytes = 4096;
// Bounds the work of one receive() so a fast sender cannot keep the caller reading forever.
constexpr std::size_t kMaxReadPerCall = 64 * 1024;

// Whatever the socket layer calls it (EOF, ECONNRESET, EPIPE), the peer is gone and the caller's
// answer is the same: reconnect.
Error as_loss(const Error& e) {
  if (e.code == Errc::kIo) return proto::make_error(Errc::kClosed, e.message);
  return e;
}

}  // namespace

Result<Connection> Connection::handshake(proto::TcpStream stream, int timeout_ms) {
  const auto cookie = encode_cookie(0);
  if (!cookie) return cookie.error();
  if (auto s = stream.send_all(*cookie); !s) return as_loss(s.error());
  std::array<std::uint8_t, kCookieSize> theirs{};
  if (auto s = stream.receive_exact(theirs, timeout_ms); !s) return as_loss(s.error());
  const auto peer = decode_cookie(theirs);
  if (!peer) return peer.error();
  return Connection(std::move(stream), *peer);
}

Status Connection::send_framed(const Result<std::vector<std::uint8_t>>& framed) {
  if (error_) return *error_;
  if (!framed) return framed.error();
  if (auto s = stream_.send_all(*framed); !s) {
    error_ = as_loss(s.error());
    return *error_;
  }
  ++sequence_;
  return proto::ok_status();
}

Status Connection::send(const MessageView& m) { return send_framed(encode_message(m, sequence_)); }

Status Connection::describe_sender(std::int32_t id, std::string_view name, TimeVal time) {
  return send_framed(encode_sender_description(id, name, time, sequence_));
}

Status Connection::describe_type(std::int32_t id, std::string_view name, TimeVal time) {
  return send_framed(encode_type_description(id, name, time, sequence_));
}

Result<std::vector<Message>> Connection::receive(int timeout_ms) {
  if (error_) return *error_;
  std::vector<Message> out;
  std::array<std::uint8_t, kChunkBytes> chunk{};
  int wait_ms = timeout_ms;
  for (std::size_t read = 0; read < kMaxReadPerCall && !error_;) {
    const auto n = stream_.receive_some(chunk, wait_ms);
    if (!n) {
      if (n.error().code != Errc::kTimeout) error_ = as_loss(n.error());
      break;
    }
    read += *n;
    wait_ms = 0;  // only the first read waits; after it, take what is already there
    framer_.feed(std::span<const std::uint8_t>(chunk).first(*n));
    // Drain after every chunk so the framer never holds more than one message plus one chunk.
    while (true) {
      auto m = framer_.next();
      if (!m) {
        error_ = m.error();
        break;
      }
      if (!m->has_value()) break;
      out.push_back(std::move(**m));
    }
  }
  if (error_ && out.empty()) return *error_;
  return out;
}

void Connection::abort(Error e) {
  if (!error_) error_ = std::move(e);
}

}  // namespace pogo::vrpn
