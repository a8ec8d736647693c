#include <cerrno>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include "pogo/protocols/sockets.hpp"
#include "socket_util.hpp"

namespace pogo::proto {

Result<TcpStream> TcpStream::connect(const Endpoint& to, int timeout_ms) {
  const auto sa = detail::to_sockaddr(to);
  if (!sa) return sa.error();
  Fd fd(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0));
  if (fd.get() < 0) return detail::os_error("socket");
  if (::connect(fd.get(), reinterpret_cast<const sockaddr*>(&*sa), sizeof(*sa)) != 0) {
    if (errno != EINPROGRESS) return detail::os_error("connect " + to.str());
    pollfd p{fd.get(), POLLOUT, 0};
    const int n = ::poll(&p, 1, timeout_ms);
    if (n == 0) return make_error(Errc::kTimeout, "connect " + to.str() + " timed out");
    int err = 0;
    socklen_t len = sizeof(err);
    ::getsockopt(fd.get(), SOL_SOCKET, SO_ERROR, &err, &len);
    if (n < 0 || err != 0) {
      errno = err != 0 ? err : errno;
      return detail::os_error("connect " + to.str());
    }
  }
  ::fcntl(fd.get(), F_SETFL, ::fcntl(fd.get(), F_GETFL) & ~O_NONBLOCK);
  const int one = 1;
  ::setsockopt(fd.get(), IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
  return TcpStream(std::move(fd));
}

Status TcpStream::send_all(std::span<const std::uint8_t> bytes) const {
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(fd_.get(), bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EINTR) continue;
      return detail::os_error("send");
    }
    sent += static_cast<std::size_t>(n);
  }
  return ok_status();
}

Result<std::size_t> TcpStream::receive_some(std::span<std::uint8_t> buf, int timeout_ms) const {
  if (auto w = detail::wait_readable(fd_.get(), timeout_ms); !w) return w.error();
  while (true) {
    const ssize_t n = ::recv(fd_.get(), buf.data(), buf.size(), 0);
    if (n > 0) return static_cast<std::size_t>(n);
    if (n == 0) return make_error(Errc::kClosed, "the peer closed the connection");
    if (errno != EINTR) return detail::os_error("recv");
  }
}

Status TcpStream::receive_exact(std::span<std::uint8_t> buf, int timeout_ms) const {
  std::size_t got = 0;
  while (got < buf.size()) {
    const auto n = receive_some(buf.subspan(got), timeout_ms);
    if (!n) return n.error();
    got += *n;
  }
  return ok_status();
}

Result<TcpListener> TcpListener::listen(const std::string& host, std::uint16_t port) {
  const auto sa = detail::to_sockaddr(Endpoint{host, port});
  if (!sa) return sa.error();
  Fd fd(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0));
  if (fd.get() < 0) return detail::os_error("socket");
  const int one = 1;
  ::setsockopt(fd.get(), SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  if (::bind(fd.get(), reinterpret_cast<const sockaddr*>(&*sa), sizeof(*sa)) != 0) {
    return detail::os_error("bind " + host + ":" + std::to_string(port));
  }
  if (::listen(fd.get(), 8) != 0) return detail::os_error("listen");
  const auto bound = detail::bound_port(fd.get());
  if (!bound) return bound.error();
  return TcpListener(std::move(fd), *bound);
}

Result<TcpStream> TcpListener::accept(int timeout_ms) const {
  if (auto w = detail::wait_readable(fd_.get(), timeout_ms); !w) return w.error();
  Fd fd(::accept4(fd_.get(), nullptr, nullptr, SOCK_CLOEXEC));
  if (fd.get() < 0) return detail::os_error("accept");
  const int one = 1;
  ::setsockopt(fd.get(), IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
  return TcpStream(std::move(fd));
}

}  // namespace pogo::proto
