// The radio link's protocol logic against a fake dongle.
#include <gtest/gtest.h>

#include "fake_crazyradio.hpp"
#include "pogo/link/crazyradio_link.hpp"

namespace pogo::link {
namespace {

using test::FakeCrazyradio;
using test::FakeRadioState;

std::unique_ptr<CrazyradioLink> open_radio(FakeRadioState& s, const std::string& uri = "radio://0/90/2M/E7E7E7E702") {
  const auto u = parse_uri(uri);
  EXPECT_TRUE(u);
  auto l = CrazyradioLink::open(std::make_unique<FakeCrazyradio>(s), std::get<RadioUri>(*u));
  EXPECT_TRUE(l) << l.error().message;
  return std::move(*l);
}

const crtp::Packet kSetpoint{3, 0, {1, 2, 3, 4}};

TEST(CrazyradioLink, ConfiguresTheDongleFromTheUri) {
  FakeRadioState s;
  open_radio(s);
  const auto has = [&](RadioRequest r, std::uint16_t v) {
    return std::find(s.requests.begin(), s.requests.end(), std::make_pair(r, v)) != s.requests.end();
  };
  EXPECT_TRUE(has(RadioRequest::kSetChannel, 90));
  EXPECT_TRUE(has(RadioRequest::kSetDataRate, 2));
  EXPECT_TRUE(has(RadioRequest::kAckEnable, 1));
  EXPECT_TRUE(has(RadioRequest::kSetRetryCount, 3));
  EXPECT_EQ(s.address, (std::vector<std::uint8_t>{0xE7, 0xE7, 0xE7, 0xE7, 0x02}));
}

TEST(CrazyradioLink, SendsTheSerializedPacketAndQueuesTheDownlink) {
  FakeRadioState s;
  s.safelink_capable = false;
  auto link = open_radio(s);
  EXPECT_FALSE(link->safelink());
  s.downlink.push_back({0x0C, 'h', 'i'});  // console text
  ASSERT_TRUE(link->send(kSetpoint));
  EXPECT_EQ(s.sent.back(), (std::vector<std::uint8_t>{0x3C, 1, 2, 3, 4}));
  const auto got = link->receive(0);
  ASSERT_TRUE(got && got->has_value());
  EXPECT_EQ((*got)->port, 0);
  EXPECT_EQ((*got)->payload, (std::vector<std::uint8_t>{'h', 'i'}));
  EXPECT_FALSE(link->receive(0)->has_value());
  EXPECT_EQ(link->stats().received, 1u);
}

TEST(CrazyradioLink, RetransmitsUntilAcknowledgedAndCountsRetries) {
  FakeRadioState s;
  s.safelink_capable = false;
  auto link = open_radio(s);
  const auto before = s.sent.size();
  s.drop_acks = 4;
  s.hardware_retries = 3;
  ASSERT_TRUE(link->send(kSetpoint));
  EXPECT_EQ(s.sent.size() - before, 5u);
  const LinkStats st = link->stats();
  EXPECT_EQ(st.lost, 4u);
  EXPECT_EQ(st.acked, 1u);
  EXPECT_EQ(st.retries, 5u * 3u + 4u);  // hardware retries of each transmission plus 4 software resends
  EXPECT_FALSE(st.link_lost);
}

TEST(CrazyradioLink, IsLostAfterAHundredUnacknowledgedPackets) {
  FakeRadioState s;
  s.safelink_capable = false;
  auto link = open_radio(s);
  s.vehicle_present = false;
  const auto before = s.sent.size();
  const auto r = link->send(kSetpoint);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, proto::Errc::kLinkLost);
  EXPECT_EQ(s.sent.size() - before, 100u);
  EXPECT_TRUE(link->stats().link_lost);
  s.vehicle_present = true;
  EXPECT_EQ(link->send(kSetpoint).error().code, proto::Errc::kLinkLost) << "a lost link stays lost";
}

TEST(CrazyradioLink, PollsWithNullPacketsAndBacksOffWhenIdle) {
  FakeRadioState s;
  s.safelink_capable = false;
  auto link = open_radio(s);
  const auto before = s.sent.size();
  // Ten empty ACKs in a row at 1 ms intervals: every call polls.
  double t = 0.0;
  for (int i = 0; i < 10; ++i, t += 0.001) ASSERT_TRUE(link->idle(t));
  EXPECT_EQ(s.sent.size() - before, 10u);
  EXPECT_EQ(s.sent.back(), std::vector<std::uint8_t>{0xFF});
  // Now backing off: over the next 50 ms of 1 ms calls, one poll per 10 ms.
  const auto mid = s.sent.size();
  for (int i = 0; i < 50; ++i, t += 0.001) ASSERT_TRUE(link->idle(t));
  EXPECT_NEAR(static_cast<double>(s.sent.size() - mid), 5.0, 1.0);
  // Data from the vehicle ends the back-off.
  s.downlink.push_back({0x0C, 'x'});
  t += 0.02;
  ASSERT_TRUE(link->idle(t));
  const auto after_data = s.sent.size();
  ASSERT_TRUE(link->idle(t + 0.001));
  EXPECT_EQ(s.sent.size(), after_data + 1) << "polls at once again after a non-empty ACK";
  EXPECT_TRUE(link->receive(0)->has_value());
}

TEST(CrazyradioLink, SafelinkTogglesAndDropsDuplicates) {
  FakeRadioState s;
  auto link = open_radio(s);
  ASSERT_TRUE(link->safelink());
  s.downlink.push_back({0x0C, 'a'});
  s.downlink.push_back({0x0C, 'b'});
  s.drop_acks = 1;  // first transmission lost: the retransmission carries the same toggle
  ASSERT_TRUE(link->send(kSetpoint));
  ASSERT_TRUE(link->send(kSetpoint));
  EXPECT_EQ(s.duplicates_dropped, 0);
  const auto n = s.sent.size();
  EXPECT_NE(s.sent[n - 1][0] & 0x08, s.sent[n - 2][0] & 0x08) << "uplink toggle flips per acknowledged packet";
  EXPECT_EQ(s.sent[n - 2][0] & 0x08, s.sent[n - 3][0] & 0x08) << "a retransmission keeps its toggle";
  EXPECT_EQ(link->receive(0)->value().payload, std::vector<std::uint8_t>{'a'});
  EXPECT_EQ(link->receive(0)->value().payload, std::vector<std::uint8_t>{'b'});
  EXPECT_EQ(link->stats().received, 2u);
}

TEST(CrazyradioLink, RejectsOversizedPackets) {
  FakeRadioState s;
  auto link = open_radio(s);
  EXPECT_EQ(link->send(crtp::Packet{3, 0, std::vector<std::uint8_t>(31, 0)}).error().code, proto::Errc::kOversized);
}

TEST(CrazyradioLink, OpeningWithoutADongleIsAnError) {
  // No Crazyradio is attached to this machine: the libusb layer must say so, not crash.
  const auto l = open_link("radio://0/80/2M/E7E7E7E7E7");
  ASSERT_FALSE(l);
  EXPECT_EQ(l.error().code, proto::Errc::kIo);
}

}  // namespace
}  // namespace pogo::link
