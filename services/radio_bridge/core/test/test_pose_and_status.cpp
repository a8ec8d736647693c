#include <gtest/gtest.h>

#include <cmath>

#include "pogo/crtp/codec.hpp"
#include "radio_bridge_test_support.hpp"

namespace pogo::radio_bridge {
namespace {

using test::kMs;
using test::kT0;

using test::pose_at;

Params with_pose_rate(double hz) {
  Params p = test::shipped();
  p.pose_rate_hz = hz;
  return p;
}

TEST(PoseForwarding, APoseBecomesAnExternalPosePacket) {
  RadioBridge bridge(test::shipped(), test::kVehicle);
  const auto packet = bridge.on_pose(pose_at({1.0, -0.5, 0.25}, kT0), kT0);
  ASSERT_TRUE(packet.has_value());
  const test::Bytes wire = test::wire(*packet);
  ASSERT_EQ(wire.size(), 30u);
  EXPECT_EQ(wire[0], 0x6D) << "port 6, channel 1";
  EXPECT_EQ(wire[1], 0x08) << "external pose";
  // x = 1.0f = 0x3F800000, little-endian.
  EXPECT_EQ(test::Bytes(wire.begin() + 2, wire.begin() + 6), (test::Bytes{0x00, 0x00, 0x80, 0x3F}));
  const auto back = crtp::decode<crtp::ExternalPose>(*packet);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->position_m, (crtp::Vec3f{1.0f, -0.5f, 0.25f}));
  EXPECT_FLOAT_EQ(back->attitude.z, static_cast<float>(std::sin(0.15)));
  EXPECT_FLOAT_EQ(back->attitude.w, static_cast<float>(std::cos(0.15)));
  EXPECT_EQ(bridge.counters().poses_forwarded, 1u);
}

TEST(PoseForwarding, RateLimitHalvesA100HzStreamAt50Hz) {
  RadioBridge bridge(with_pose_rate(50.0), test::kVehicle);
  int sent = 0;
  for (int k = 0; k < 100; ++k) {
    const std::int64_t t = kT0 + k * 10 * kMs;
    if (bridge.on_pose(pose_at({0, 0, 0.3}, t), t)) ++sent;
  }
  EXPECT_EQ(sent, 50);
  EXPECT_EQ(bridge.counters().poses_rate_limited, 50u);
}

TEST(PoseForwarding, AJitteryStreamAtTheLimitRateIsNotThinned) {
  RadioBridge bridge(with_pose_rate(100.0), test::kVehicle);
  int sent = 0;
  for (int k = 0; k < 100; ++k) {
    const std::int64_t jitter = (k % 2 == 0 ? 1 : -1) * 400'000;  // +-0.4 ms
    const std::int64_t t = kT0 + k * 10 * kMs + jitter;
    if (bridge.on_pose(pose_at({0, 0, 0.3}, t), t)) ++sent;
  }
  EXPECT_EQ(sent, 100);
}

TEST(PoseForwarding, TheAverageNeverExceedsTheLimit) {
  RadioBridge bridge(with_pose_rate(100.0), test::kVehicle);
  int sent = 0;
  for (int k = 0; k < 10'000; ++k) {  // 1 kHz for ten seconds
    const std::int64_t t = kT0 + k * kMs;
    if (bridge.on_pose(pose_at({0, 0, 0.3}, t), t)) ++sent;
  }
  // The slack lets the second pose go 1 ms early; from then on one per 10 ms.
  EXPECT_EQ(sent, 1001);
}

TEST(PoseForwarding, UntrackedNonFiniteAndNonUnitPosesAreRejected) {
  RadioBridge bridge(test::shipped(), test::kVehicle);
  graph::MocapPose p = pose_at({0, 0, 0.3}, kT0);
  p.tracking_valid = false;
  EXPECT_FALSE(bridge.on_pose(p, kT0));
  p = pose_at({NAN, 0, 0.3}, kT0);
  EXPECT_FALSE(bridge.on_pose(p, kT0));
  p = pose_at({1e40, 0, 0.3}, kT0);
  EXPECT_FALSE(bridge.on_pose(p, kT0)) << "beyond float: the encoder refuses it";
  p = pose_at({0, 0, 0.3}, kT0);
  p.attitude.coeffs() *= 2.0;
  EXPECT_FALSE(bridge.on_pose(p, kT0)) << "not a rotation: the encoder refuses it";
  EXPECT_EQ(bridge.counters().poses_rejected, 4u);
  p = pose_at({0, 0, 0.3}, kT0);
  p.vehicle_id = test::kVehicle + 1;
  EXPECT_FALSE(bridge.on_pose(p, kT0));
  EXPECT_EQ(bridge.counters().foreign, 1u);
  EXPECT_TRUE(bridge.on_pose(pose_at({0, 0, 0.3}, kT0), kT0)) << "rejections do not use up the rate";
}

TEST(BridgeStatus, TheLinkWindowRunsFromThePreviousSummary) {
  LinkSummariser link;
  link::LinkStats first;
  first.sent = 100;
  first.acked = 95;
  first.lost = 5;
  first.retries = 12;
  const LinkSummary s1 = link.summarise(kT0 + 10 * kMs, first);
  EXPECT_EQ(s1.total.sent, 100u);
  EXPECT_EQ(s1.window_s, 0.0) << "no window before the second summary";

  link::LinkStats second = first;
  second.sent = 300;
  second.acked = 285;
  second.lost = 15;
  second.retries = 20;
  const LinkSummary s2 = link.summarise(kT0 + 1010 * kMs, second);
  EXPECT_DOUBLE_EQ(s2.window_s, 1.0);
  EXPECT_EQ(s2.window_sent, 200u);
  EXPECT_EQ(s2.window_lost, 10u);
  EXPECT_EQ(s2.window_retries, 8u);
  EXPECT_DOUBLE_EQ(s2.window_loss_ratio, 0.05);
  EXPECT_DOUBLE_EQ(s2.window_sent_per_s, 200.0);

  link::LinkStats reopened;
  reopened.sent = 10;
  reopened.lost = 1;
  reopened.link_lost = true;
  const LinkSummary s3 = link.summarise(kT0 + 2010 * kMs, reopened);
  EXPECT_EQ(s3.window_sent, 10u) << "totals went backwards: a new window from zero";
  EXPECT_EQ(s3.window_lost, 1u);
  EXPECT_TRUE(s3.total.link_lost);
}

TEST(BridgeStatus, TheLinkStatusSampleCarriesTotalsWindowAgeAndLatencies) {
  RadioBridge bridge(test::shipped(), test::kVehicle);
  link::LinkStats stats;
  stats.sent = 50;
  stats.acked = 48;
  stats.lost = 2;
  stats.received = 7;
  const graph::RadioLinkStatus before = bridge.link_status(kT0, stats, "udp://127.0.0.1:19950");
  EXPECT_EQ(before.command_age_s, -1.0) << "no command yet";
  EXPECT_TRUE(before.latency_us.empty());
  EXPECT_EQ(before.window_s, 0.0);

  auto c = test::command(graph::CommandKind::kFly, kT0 + 100 * kMs);
  c.time.mocap_stamp_ns = kT0 + 97 * kMs;
  (void)bridge.on_command(c, kT0 + 100 * kMs);
  bridge.on_sent(c, kT0 + 100 * kMs + 250'000);  // left 3.25 ms after the mocap frame
  auto unstamped = c;
  unstamped.time.mocap_stamp_ns = 0;
  bridge.on_sent(unstamped, kT0 + 101 * kMs);  // no mocap frame: no latency
  stats.sent = 150;
  stats.lost = 12;
  const graph::RadioLinkStatus s = bridge.link_status(kT0 + 1000 * kMs, stats, "udp://127.0.0.1:19950");
  EXPECT_EQ(s.vehicle_id, test::kVehicle);
  EXPECT_EQ(s.uri, "udp://127.0.0.1:19950");
  EXPECT_EQ(s.sent, 150u);
  EXPECT_EQ(s.acked, 48u);
  EXPECT_EQ(s.received, 7u);
  EXPECT_DOUBLE_EQ(s.command_age_s, 0.9);
  EXPECT_DOUBLE_EQ(s.window_s, 1.0);
  EXPECT_DOUBLE_EQ(s.window_loss_ratio, 0.1);
  EXPECT_DOUBLE_EQ(s.window_sent_per_s, 100.0);
  EXPECT_EQ(s.latency_us, std::vector<std::uint32_t>{3250});
  EXPECT_TRUE(bridge.link_status(kT0 + 2000 * kMs, stats, "x").latency_us.empty()) << "latencies are reported once";
}

}  // namespace
}  // namespace pogo::radio_bridge
