// Several vehicles on one Crazyradio: per-packet switching, broadcasts, and the bound that keeps one silent vehicle
// from holding the radio.
#include <gtest/gtest.h>

#include <algorithm>

#include "fake_crazyradio.hpp"
#include "pogo/link/link_opener.hpp"

namespace pogo::link {
namespace {

using test::FakeAirspace;
using test::FakeRadioState;
using test::FakeSharedCrazyradio;

const crtp::Packet kSetpoint{3, 0, {1, 2, 3, 4}};

struct Fleet {
  FakeAirspace air;
  FakeRadioState one, two;
  int dongles_opened = 0;
  LinkOpener opener{[this](int) -> proto::Result<std::unique_ptr<UsbTransport>> {
    ++dongles_opened;
    return std::unique_ptr<UsbTransport>(std::make_unique<FakeSharedCrazyradio>(air));
  }};
  Fleet(int channel_two = 80) {
    one.safelink_capable = two.safelink_capable = false;
    air.stations = {{80, 0xE7E7E7E701ULL, &one}, {channel_two, 0xE7E7E7E702ULL, &two}};
  }
  std::unique_ptr<Link> open(const std::string& uri, bool safelink = false) {
    // Without safelink unless asked: no negotiation among the counted packets.
    auto l = opener.open(safelink ? uri : uri + "?safelink=0");
    EXPECT_TRUE(l) << l.error().message;
    return l ? std::move(*l) : nullptr;
  }
  long count(RadioRequest r) const {
    return std::count_if(air.requests.begin(), air.requests.end(), [&](const auto& q) { return q.first == r; });
  }
};

TEST(SharedRadio, SwitchesTheAddressPerPacketAndOnlyWhenItChanges) {
  Fleet f;
  auto a = f.open("radio://0/80/2M/E7E7E7E701");
  auto b = f.open("radio://0/80/2M/E7E7E7E702");
  EXPECT_EQ(f.dongles_opened, 1) << "one dongle index, one USB device";
  const auto addresses_before = f.count(RadioRequest::kSetAddress);
  ASSERT_TRUE(a->send(kSetpoint));
  ASSERT_TRUE(a->send(kSetpoint));
  ASSERT_TRUE(b->send(kSetpoint));
  ASSERT_TRUE(a->send(kSetpoint));
  EXPECT_EQ(f.one.sent.size(), 3u);
  EXPECT_EQ(f.two.sent.size(), 1u);
  // Opening b left the dongle at b's address: b -> a, a -> b, b -> a; a -> a costs nothing.
  EXPECT_EQ(f.count(RadioRequest::kSetAddress) - addresses_before, 3);
  EXPECT_EQ(f.count(RadioRequest::kSetChannel), 1) << "one channel for both: set once";
}

TEST(SharedRadio, TunesTheChannelTooWhenVehiclesDiffer) {
  Fleet f(90);
  auto a = f.open("radio://0/80/2M/E7E7E7E701");
  auto b = f.open("radio://0/90/2M/E7E7E7E702");
  ASSERT_TRUE(b->send(kSetpoint));
  ASSERT_TRUE(a->send(kSetpoint));
  EXPECT_EQ(f.one.sent.size(), 1u);
  EXPECT_EQ(f.two.sent.size(), 1u);
  EXPECT_EQ(f.air.channel, 80);
}

TEST(SharedRadio, BroadcastsWithoutAckToTheBroadcastAddressAndTurnsTheAckBackOn) {
  Fleet f;
  auto a = f.open("radio://0/80/2M/E7E7E7E701");
  const auto radio = f.opener.radio(0);
  ASSERT_TRUE(radio);
  const std::vector<std::uint8_t> bytes{0x6D, 0x09, 1, 2, 3};
  ASSERT_TRUE(radio->broadcast(RadioUri{0, 80, DataRate::k2M, 0xE7E7E7E701ULL, false}, bytes));
  ASSERT_EQ(f.air.broadcasts.size(), 1u);
  EXPECT_EQ(f.air.broadcasts[0].address, kBroadcastAddress);
  EXPECT_EQ(f.air.broadcasts[0].channel, 80);
  EXPECT_EQ(f.air.broadcasts[0].bytes, bytes);
  EXPECT_EQ(f.air.reads_without_answer, 0) << "an unacknowledged packet has no IN transaction";
  EXPECT_TRUE(f.one.sent.empty());
  ASSERT_TRUE(a->send(kSetpoint));
  EXPECT_TRUE(f.air.ack);
  EXPECT_EQ(f.one.sent.size(), 1u);
  EXPECT_EQ(radio->counters().broadcasts, 1u);
}

TEST(SharedRadio, ASilentVehicleCostsTheOthersAFewTransmissionsPerPacketNotAHundred) {
  Fleet f;
  auto a = f.open("radio://0/80/2M/E7E7E7E701");
  auto b = f.open("radio://0/80/2M/E7E7E7E702");
  f.two.vehicle_present = false;
  const auto exchanges_before = f.opener.radio(0)->counters().exchanges;
  const auto r = b->send(kSetpoint);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, proto::Errc::kTimeout);
  EXPECT_EQ(f.opener.radio(0)->counters().exchanges - exchanges_before, 3u) << "RadioTiming::shared_attempts_per_send";
  EXPECT_FALSE(b->stats().link_lost);
  ASSERT_TRUE(a->send(kSetpoint)) << "the other vehicle gets through at once";
  // Still lost after a hundred unacknowledged transmissions in a row, over as many packets as that takes.
  proto::Errc last = proto::Errc::kTimeout;
  for (int i = 0; i < 40 && last != proto::Errc::kLinkLost; ++i) last = b->send(kSetpoint).error().code;
  EXPECT_EQ(last, proto::Errc::kLinkLost);
  EXPECT_TRUE(b->stats().link_lost);
  EXPECT_EQ(b->stats().lost, 100u);
  EXPECT_FALSE(a->stats().link_lost);
}

TEST(SharedRadio, AfterAPacketGivenUpOnWhoseAckAloneWasLostSafelinkIsInStepAgain) {
  Fleet f;
  f.one.safelink_capable = true;
  auto a = f.open("radio://0/80/2M/E7E7E7E701", true);
  auto b = f.open("radio://0/80/2M/E7E7E7E702");
  ASSERT_TRUE(f.one.safelink_on);
  f.one.lose_acks = 3;  // the packet arrives, its three ACKs are lost: given up on, the firmware's toggle moved on
  EXPECT_EQ(a->send(crtp::Packet{3, 0, {1}}).error().code, proto::Errc::kTimeout);
  ASSERT_TRUE(a->send(crtp::Packet{3, 0, {2}}));
  ASSERT_EQ(f.one.delivered.size(), 2u) << "the next packet must not be taken for a duplicate";
  EXPECT_EQ(f.one.delivered[0].back(), 1);
  EXPECT_EQ(f.one.delivered[1].back(), 2);
  ASSERT_TRUE(a->send(crtp::Packet{3, 0, {3}}));
  EXPECT_EQ(f.one.delivered.size(), 3u);
}

TEST(SharedRadio, ALinkClosedLeavesTheDongleToTheOthers) {
  Fleet f;
  auto a = f.open("radio://0/80/2M/E7E7E7E701");
  {
    auto b = f.open("radio://0/80/2M/E7E7E7E702");
    EXPECT_EQ(f.opener.radio(0)->users(), 2);
  }
  EXPECT_EQ(f.opener.radio(0)->users(), 1) << "alone again: a's packets are retransmitted until acknowledged";
  f.one.drop_acks = 5;
  EXPECT_TRUE(a->send(kSetpoint));
}

TEST(SharedRadio, SetpointsAreThePollsOfABusyVehicle) {
  Fleet f;
  auto a = f.open("radio://0/80/2M/E7E7E7E701");
  double t = 0.0;
  for (int i = 0; i < 20; ++i, t += 0.001) ASSERT_TRUE(a->idle(t));  // into the back-off
  const auto before = f.one.sent.size();
  // A setpoint every 5 ms, idle() every 1 ms: each setpoint's ACK polls, no null packet is needed.
  for (int i = 0; i < 100; ++i, t += 0.001) {
    if (i % 5 == 0) {
      ASSERT_TRUE(a->send(kSetpoint));
    }
    ASSERT_TRUE(a->idle(t));
  }
  const auto nulls = std::count(f.one.sent.begin() + static_cast<std::ptrdiff_t>(before), f.one.sent.end(), std::vector<std::uint8_t>{0xFF});
  EXPECT_EQ(nulls, 0);
  EXPECT_EQ(f.one.sent.size() - before, 20u);
  // The setpoints stop: the polls resume, once per back-off period.
  const auto quiet = f.one.sent.size();
  for (int i = 0; i < 50; ++i, t += 0.001) ASSERT_TRUE(a->idle(t));
  EXPECT_NEAR(static_cast<double>(f.one.sent.size() - quiet), 5.0, 1.0);
}

TEST(LinkOpener, AFailedDongleIsTriedAgainOnTheNextLink) {
  FakeAirspace air;
  int attempts = 0;
  LinkOpener opener([&](int) -> proto::Result<std::unique_ptr<UsbTransport>> {
    if (++attempts == 1) return proto::make_error(proto::Errc::kIo, "no Crazyradio 0");
    return std::unique_ptr<UsbTransport>(std::make_unique<FakeSharedCrazyradio>(air));
  });
  EXPECT_FALSE(opener.open("radio://0/80/2M/E7E7E7E701?safelink=0"));
  EXPECT_EQ(opener.radio(0), nullptr);
  EXPECT_TRUE(opener.open("radio://0/80/2M/E7E7E7E701?safelink=0"));
  EXPECT_NE(opener.radio(0), nullptr);
  EXPECT_EQ(attempts, 2);
}

}  // namespace
}  // namespace pogo::link
