#include <gtest/gtest.h>

#include "pogo/protocols/sockets.hpp"

namespace pogo::proto {
namespace {

TEST(Sockets, UdpOnLoopback) {
  auto a = UdpSocket::bind("127.0.0.1", 0);
  auto b = UdpSocket::bind("127.0.0.1", 0);
  ASSERT_TRUE(a && b);
  const std::vector<std::uint8_t> msg{1, 2, 3};
  ASSERT_TRUE(a->send_to(msg, Endpoint{"127.0.0.1", b->local_port()}));
  const auto got = b->receive(1000);
  ASSERT_TRUE(got) << got.error().message;
  EXPECT_EQ(got->bytes, msg);
  EXPECT_EQ(got->from.port, a->local_port());
  EXPECT_EQ(b->receive(0).error().code, Errc::kTimeout);
}

TEST(Sockets, TcpOnLoopback) {
  auto l = TcpListener::listen("127.0.0.1", 0);
  ASSERT_TRUE(l);
  auto c = TcpStream::connect(Endpoint{"127.0.0.1", l->local_port()}, 1000);
  ASSERT_TRUE(c) << c.error().message;
  auto s = l->accept(1000);
  ASSERT_TRUE(s);
  const std::vector<std::uint8_t> msg{9, 8, 7, 6};
  ASSERT_TRUE(c->send_all(msg));
  std::vector<std::uint8_t> buf(4);
  ASSERT_TRUE(s->receive_exact(buf, 1000));
  EXPECT_EQ(buf, msg);
}

TEST(Sockets, BadAddressesAreErrorsNotLookups) {
  EXPECT_EQ(UdpSocket::bind("example.invalid", 0).error().code, Errc::kBadValue);
  EXPECT_TRUE(parse_ipv4("localhost"));
  EXPECT_FALSE(parse_ipv4("256.1.1.1"));
}

}  // namespace
}  // namespace pogo::proto

namespace pogo::proto {
namespace {

TEST(Sockets, AUdpPortHeldByAnotherSocketIsAnError) {
  auto first = UdpSocket::bind("127.0.0.1", 0);
  ASSERT_TRUE(first);
  auto second = UdpSocket::bind("127.0.0.1", first->local_port());
  ASSERT_FALSE(second);
  EXPECT_NE(second.error().message.find("another process holds this port"), std::string::npos) << second.error().message;
  // Multicast receivers share their group's port on purpose.
  auto shared_a = UdpSocket::bind_shared("127.0.0.1", 0);
  ASSERT_TRUE(shared_a);
  EXPECT_TRUE(UdpSocket::bind_shared("127.0.0.1", shared_a->local_port()));
}

}  // namespace
}  // namespace pogo::proto
