#pragma once
// Internals shared by the socket wrappers.
#include <netinet/in.h>

#include "pogo/protocols/sockets.hpp"

namespace pogo::proto::detail {

Result<sockaddr_in> to_sockaddr(const Endpoint& e);
Endpoint from_sockaddr(const sockaddr_in& sa);
Error os_error(const std::string& what);
Status wait_readable(int fd, int timeout_ms);
Result<std::uint16_t> bound_port(int fd);

}  // namespace pogo::proto::detail
