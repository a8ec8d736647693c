#pragma once
// Thin POSIX socket wrappers (IPv4). Hosts are numeric addresses or "localhost"; nothing here does a
// DNS lookup. Every call returns an Error instead of throwing; timeouts are in milliseconds.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "pogo/protocols/result.hpp"

namespace pogo::proto {

struct Endpoint {
  std::string host = "127.0.0.1";
  std::uint16_t port = 0;
  std::string str() const { return host + ":" + std::to_string(port); }
  bool operator==(const Endpoint&) const = default;
};

struct Datagram {
  std::vector<std::uint8_t> bytes;
  Endpoint from;
};

/// Owns a file descriptor; move-only.
class Fd {
 public:
  Fd() = default;
  explicit Fd(int fd) : fd_(fd) {}
  Fd(Fd&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
  Fd& operator=(Fd&& o) noexcept;
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd();
  int get() const { return fd_; }

 private:
  int fd_ = -1;
};

class UdpSocket {
 public:
  /// Binds to host:port (port 0 = any free port). A port another socket holds is an error (no
  /// SO_REUSEADDR): a second emulator or bridge on the same port must fail, not share the datagrams.
  static Result<UdpSocket> bind(const std::string& host, std::uint16_t port);
  /// Binds with SO_REUSEADDR, for a multicast receiver: several clients on one host share a group's port.
  static Result<UdpSocket> bind_shared(const std::string& host, std::uint16_t port);

  Status send_to(std::span<const std::uint8_t> bytes, const Endpoint& to) const;
  /// Waits up to timeout_ms (0 = poll, -1 = forever) for one datagram.
  Result<Datagram> receive(int timeout_ms) const;
  /// Joins a multicast group on the interface with the given local address.
  Status join_multicast(const std::string& group, const std::string& interface_address) const;

  std::uint16_t local_port() const { return port_; }
  int fd() const { return fd_.get(); }

 private:
  static Result<UdpSocket> open(const std::string& host, std::uint16_t port, bool shared);
  UdpSocket(Fd fd, std::uint16_t port) : fd_(std::move(fd)), port_(port) {}
  Fd fd_;
  std::uint16_t port_ = 0;
};

class TcpStream {
 public:
  static Result<TcpStream> connect(const Endpoint& to, int timeout_ms);

  Status send_all(std::span<const std::uint8_t> bytes) const;
  /// Reads what is available (at most buf.size() bytes), waiting up to timeout_ms for the first byte.
  Result<std::size_t> receive_some(std::span<std::uint8_t> buf, int timeout_ms) const;
  /// Reads exactly buf.size() bytes or fails (kTimeout, kClosed).
  Status receive_exact(std::span<std::uint8_t> buf, int timeout_ms) const;
  int fd() const { return fd_.get(); }

 private:
  friend class TcpListener;
  explicit TcpStream(Fd fd) : fd_(std::move(fd)) {}
  Fd fd_;
};

class TcpListener {
 public:
  static Result<TcpListener> listen(const std::string& host, std::uint16_t port);
  Result<TcpStream> accept(int timeout_ms) const;
  std::uint16_t local_port() const { return port_; }

 private:
  TcpListener(Fd fd, std::uint16_t port) : fd_(std::move(fd)), port_(port) {}
  Fd fd_;
  std::uint16_t port_ = 0;
};

/// Parses a numeric IPv4 address or "localhost".
Result<std::uint32_t> parse_ipv4(const std::string& host);

}  // namespace pogo::proto
