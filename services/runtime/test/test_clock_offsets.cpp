#include "pogo/service/clock_offsets.hpp"

#include <gtest/gtest.h>

namespace pogo::service {
namespace {

constexpr std::int64_t kS = 1'000'000'000;
constexpr std::int64_t kMs = 1'000'000;

/// An exchange with a peer whose clock is `offset` ahead, `out` and `back` on the wire, `busy` in the peer.
ClockExchange exchange(std::int64_t t0, std::int64_t offset, std::int64_t out, std::int64_t back, std::int64_t busy = 0) {
  const std::int64_t t1 = t0 + out + offset;
  const std::int64_t t2 = t1 + busy;
  return {t0, t1, t2, t2 - offset + back, std::nullopt};
}

TEST(ClockExchange, OffsetAndRoundTripOfASymmetricExchangeAreExact) {
  const auto e = exchange(100 * kS, 300 * kMs, 200'000, 200'000, 50'000);
  EXPECT_EQ(e.offset_ns(), 300 * kMs);
  EXPECT_EQ(e.round_trip_ns(), 400'000);
  EXPECT_TRUE(e.plausible());
}

TEST(ClockExchange, AnAsymmetricExchangeErrsByHalfTheDifferenceOfItsLegs) {
  const auto e = exchange(100 * kS, -20 * kMs, 3 * kMs, 1 * kMs);
  EXPECT_EQ(e.offset_ns(), -20 * kMs + 1 * kMs);  // (out - back) / 2
  EXPECT_LE(std::llabs(e.offset_ns() + 20 * kMs), e.round_trip_ns() / 2);
}

TEST(ClockExchange, ImplausibleExchangesAreRefused) {
  auto e = exchange(100 * kS, 0, kMs, kMs);
  e.received_ns = e.sent_ns - 1;  // came back before it left
  EXPECT_FALSE(e.plausible());
  e = exchange(100 * kS, 0, kMs, kMs);
  e.peer_sent_ns = e.peer_received_ns - 1;
  EXPECT_FALSE(e.plausible());
  e = exchange(100 * kS, 0, kMs, kMs, 10 * kMs);
  e.received_ns = e.sent_ns + kMs;  // the peer claims to have been busy longer than the whole exchange
  EXPECT_FALSE(e.plausible());
  ClockOffsets offsets;
  EXPECT_FALSE(offsets.add("pogo-estimator", e));
  EXPECT_EQ(offsets.implausible(), 1u);
  EXPECT_FALSE(offsets.estimate("pogo-estimator", 100 * kS));
}

TEST(ClockOffsets, TheShortestRoundTripOfTheWindowWins) {
  ClockOffsets offsets;
  const std::int64_t truth = 7 * kMs;
  // Delayed echoes (a busy network leg) bias their own offsets by up to 10 ms; one quick exchange among them.
  for (int i = 0; i < 7; ++i) offsets.add("peer", exchange((100 + i) * kS, truth, 100'000, 20 * kMs));
  offsets.add("peer", exchange(108 * kS, truth, 100'000, 120'000));
  const auto est = offsets.estimate("peer", 108 * kS + kMs);
  ASSERT_TRUE(est);
  EXPECT_EQ(est->round_trip_ns, 220'000);
  EXPECT_EQ(est->offset_ns, truth - 10'000);
  EXPECT_EQ(est->exchanges, ClockOffsets::kWindow);
  // The window holds kWindow exchanges: eight slow ones push the quick one out.
  for (int i = 0; i < 8; ++i) offsets.add("peer", exchange((110 + i) * kS, truth, 100'000, 20 * kMs));
  EXPECT_EQ(offsets.estimate("peer", 118 * kS)->round_trip_ns, 100'000 + 20 * kMs);
}

TEST(ClockOffsets, ARestartedPeerStartsANewWindow) {
  // A controller 300 ms ahead, restarted 8 ms ahead: its predecessor's quick exchanges must not outlive it.
  ClockOffsets offsets;
  for (int i = 0; i < 8; ++i) {
    auto e = exchange((100 + i) * kS, 300 * kMs, 100'000, 100'000);
    e.peer_instance = 11;
    offsets.add("pogo-controller", e);
  }
  auto e = exchange(110 * kS, 8 * kMs, 2 * kMs, 2 * kMs);  // slower than every one before it
  e.peer_instance = 12;
  offsets.add("pogo-controller", e);
  const auto est = offsets.estimate("pogo-controller", 110 * kS + 5 * kMs);
  ASSERT_TRUE(est);
  EXPECT_EQ(est->offset_ns, 8 * kMs);
  EXPECT_EQ(est->exchanges, 1u);
}

TEST(ClockOffsets, APeerNotHeardFromIsForgotten) {
  ClockOffsets offsets;
  offsets.add("a", exchange(100 * kS, 0, kMs, kMs));
  offsets.add("b", exchange(103 * kS, 0, kMs, kMs));
  EXPECT_TRUE(offsets.estimate("a", 104 * kS));
  EXPECT_FALSE(offsets.estimate("a", 100 * kS + ClockOffsets::kForgetAfterNs + 3 * kMs));
  ASSERT_TRUE(offsets.estimate("b", 106 * kS));
  EXPECT_EQ(offsets.estimate("b", 106 * kS)->peer, "b");
}

TEST(ClockOffsets, APeerOnThisHostGivesItsAnchorsDifferenceExactly) {
  ClockOffsets offsets;
  // Its exchange is slow and lopsided (a loaded host), but both processes read one CLOCK_MONOTONIC: the anchors say it.
  auto e = exchange(100 * kS, 2 * kMs, 9 * kMs, 100'000);
  e.same_host_offset_ns = 300 * kMs;  // the peer started 300 ms of host-clock step later
  ASSERT_TRUE(offsets.add("peer", e));
  const auto est = offsets.estimate("peer", 100 * kS + 20 * kMs);
  ASSERT_TRUE(est);
  EXPECT_TRUE(est->same_host);
  EXPECT_EQ(est->offset_ns, 300 * kMs);
  EXPECT_EQ(est->round_trip_ns, 0);
  // Restarted on another host: the window starts again from its exchanges.
  ASSERT_TRUE(offsets.add("peer", exchange(101 * kS, 5 * kMs, 100'000, 100'000)));
  EXPECT_FALSE(offsets.estimate("peer", 101 * kS + kMs)->same_host);
  EXPECT_EQ(offsets.estimate("peer", 101 * kS + kMs)->offset_ns, 5 * kMs);
  EXPECT_EQ(offsets.estimate("peer", 101 * kS + kMs)->exchanges, 1u);
}

}  // namespace
}  // namespace pogo::service
