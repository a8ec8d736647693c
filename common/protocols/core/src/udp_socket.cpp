#include <arpa/inet.h>
#include <cerrno>
#include <cstring>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include "pogo/protocols/sockets.hpp"
#include "socket_util.hpp"

namespace pogo::proto {

Fd& Fd::operator=(Fd&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.fd_;
    o.fd_ = -1;
  }
  return *this;
}

Fd::~Fd() {
  if (fd_ >= 0) ::close(fd_);
}

Result<std::uint32_t> parse_ipv4(const std::string& host) {
  if (host == "localhost") return static_cast<std::uint32_t>(INADDR_LOOPBACK);
  in_addr a{};
  if (inet_pton(AF_INET, host.c_str(), &a) != 1) {
    return make_error(Errc::kBadValue, "'" + host + "' is not an IPv4 address");
  }
  return static_cast<std::uint32_t>(ntohl(a.s_addr));
}

namespace detail {

Result<sockaddr_in> to_sockaddr(const Endpoint& e) {
  const auto ip = parse_ipv4(e.host);
  if (!ip) return ip.error();
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_port = htons(e.port);
  sa.sin_addr.s_addr = htonl(*ip);
  return sa;
}

Endpoint from_sockaddr(const sockaddr_in& sa) {
  char text[INET_ADDRSTRLEN] = {};
  inet_ntop(AF_INET, &sa.sin_addr, text, sizeof(text));
  return Endpoint{text, ntohs(sa.sin_port)};
}

Error os_error(const std::string& what) { return make_error(Errc::kIo, what + ": " + std::strerror(errno)); }

Status wait_readable(int fd, int timeout_ms) {
  pollfd p{fd, POLLIN, 0};
  while (true) {
    const int n = ::poll(&p, 1, timeout_ms);
    if (n > 0) return ok_status();
    if (n == 0) return make_error(Errc::kTimeout, "nothing arrived within " + std::to_string(timeout_ms) + " ms");
    if (errno != EINTR) return os_error("poll");
  }
}

Result<std::uint16_t> bound_port(int fd) {
  sockaddr_in sa{};
  socklen_t len = sizeof(sa);
  if (::getsockname(fd, reinterpret_cast<sockaddr*>(&sa), &len) != 0) return os_error("getsockname");
  return static_cast<std::uint16_t>(ntohs(sa.sin_port));
}

}  // namespace detail

Result<UdpSocket> UdpSocket::open(const std::string& host, std::uint16_t port, bool shared) {
  const auto sa = detail::to_sockaddr(Endpoint{host, port});
  if (!sa) return sa.error();
  Fd fd(::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0));
  if (fd.get() < 0) return detail::os_error("socket");
  const int one = 1;
  if (shared) ::setsockopt(fd.get(), SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  if (::bind(fd.get(), reinterpret_cast<const sockaddr*>(&*sa), sizeof(*sa)) != 0) {
    const bool in_use = errno == EADDRINUSE;
    auto e = detail::os_error("bind " + host + ":" + std::to_string(port));
    if (in_use) e.message += " (another process holds this port: is a second graph running? see pogo launch --domain)";
    return e;
  }
  const auto bound = detail::bound_port(fd.get());
  if (!bound) return bound.error();
  return UdpSocket(std::move(fd), *bound);
}

Result<UdpSocket> UdpSocket::bind(const std::string& host, std::uint16_t port) { return open(host, port, false); }

Result<UdpSocket> UdpSocket::bind_shared(const std::string& host, std::uint16_t port) { return open(host, port, true); }

Status UdpSocket::send_to(std::span<const std::uint8_t> bytes, const Endpoint& to) const {
  const auto sa = detail::to_sockaddr(to);
  if (!sa) return sa.error();
  const ssize_t n = ::sendto(fd_.get(), bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&*sa), sizeof(*sa));
  if (n < 0) return detail::os_error("sendto " + to.str());
  if (static_cast<std::size_t>(n) != bytes.size()) return make_error(Errc::kIo, "short datagram to " + to.str());
  return ok_status();
}

Result<Datagram> UdpSocket::receive(int timeout_ms) const {
  if (auto w = detail::wait_readable(fd_.get(), timeout_ms); !w) return w.error();
  Datagram d;
  d.bytes.resize(65536);
  sockaddr_in sa{};
  socklen_t len = sizeof(sa);
  const ssize_t n = ::recvfrom(fd_.get(), d.bytes.data(), d.bytes.size(), 0, reinterpret_cast<sockaddr*>(&sa), &len);
  if (n < 0) return detail::os_error("recvfrom");
  d.bytes.resize(static_cast<std::size_t>(n));
  d.from = detail::from_sockaddr(sa);
  return d;
}

Status UdpSocket::join_multicast(const std::string& group, const std::string& interface_address) const {
  const auto g = parse_ipv4(group);
  if (!g) return g.error();
  const auto i = parse_ipv4(interface_address);
  if (!i) return i.error();
  ip_mreq m{};
  m.imr_multiaddr.s_addr = htonl(*g);
  m.imr_interface.s_addr = htonl(*i);
  if (::setsockopt(fd_.get(), IPPROTO_IP, IP_ADD_MEMBERSHIP, &m, sizeof(m)) != 0) {
    return detail::os_error("join multicast group " + group);
  }
  return ok_status();
}

}  // namespace pogo::proto
