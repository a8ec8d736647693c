#include <gtest/gtest.h>

#include "pogo/link/udp_link.hpp"

namespace pogo::link {
namespace {

TEST(UdpLink, OneDatagramPerPacketBothWays) {
  auto vehicle = proto::UdpSocket::bind("127.0.0.1", 0);
  ASSERT_TRUE(vehicle);
  auto link = open_link("udp://127.0.0.1:" + std::to_string(vehicle->local_port()));
  ASSERT_TRUE(link) << link.error().message;
  ASSERT_TRUE((*link)->send(crtp::Packet{3, 0, {7, 8}}));
  const auto d = vehicle->receive(1000);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->bytes, (std::vector<std::uint8_t>{0x3C, 7, 8}));
  ASSERT_TRUE(vehicle->send_to(std::vector<std::uint8_t>{0x0C, 'o', 'k'}, d->from));
  const auto back = (*link)->receive(1000);
  ASSERT_TRUE(back && back->has_value());
  EXPECT_EQ((*back)->payload, (std::vector<std::uint8_t>{'o', 'k'}));
  EXPECT_EQ((*link)->stats().sent, 1u);
  EXPECT_EQ((*link)->stats().received, 1u);
  EXPECT_FALSE((*link)->receive(10)->has_value()) << "nothing more: an empty result, not an error";
}

TEST(UdpLink, DropsDatagramsFromStrangersAndRejectsGarbage) {
  auto vehicle = proto::UdpSocket::bind("127.0.0.1", 0);
  auto stranger = proto::UdpSocket::bind("127.0.0.1", 0);
  ASSERT_TRUE(vehicle && stranger);
  auto opened = UdpLink::open(UdpUri{"127.0.0.1", vehicle->local_port()});
  ASSERT_TRUE(opened);
  auto& link = **opened;
  ASSERT_TRUE(link.send(crtp::Packet{15, 0, {}}));
  const auto d = vehicle->receive(1000);
  ASSERT_TRUE(d);
  ASSERT_TRUE(stranger->send_to(std::vector<std::uint8_t>{0x0C, 'x'}, d->from));
  EXPECT_FALSE(link.receive(500)->has_value());
  EXPECT_EQ(link.foreign_datagrams(), 1u);
  ASSERT_TRUE(vehicle->send_to(std::vector<std::uint8_t>(40, 0xAA), d->from));
  const auto bad = link.receive(1000);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().code, proto::Errc::kOversized);
}

}  // namespace
}  // namespace pogo::link
