// Poses of vehicles sharing a Crazyradio, packed and broadcast.
#include <gtest/gtest.h>

#include "pogo/crtp/codec.hpp"
#include "pogo/radio_bridge/pose_broadcast.hpp"
#include "radio_bridge_test_support.hpp"

namespace pogo::radio_bridge {
namespace {

using test::kMs;
using test::kT0;
using test::pose_at;

link::RadioUri radio(int device, int channel, std::uint64_t address) {
  link::RadioUri u;
  u.device = device;
  u.channel = channel;
  u.address = address;
  return u;
}

crtp::PackedPoseItem item(std::uint8_t id, float x) {
  crtp::PackedPoseItem i;
  i.id = id;
  i.position_m = {x, 0.5f, 0.25f};
  i.attitude = {0.0f, 0.0f, 0.0f, 1.0f};
  return i;
}

TEST(PoseBroadcast, PacksTwoPosesToAPacketPerDongleAndChannel) {
  PoseBroadcast b;
  for (std::uint8_t id = 1; id <= 5; ++id) b.add(radio(0, 80, 0xE7E7E7E700ULL + id), item(id, 0.1f * id));
  b.add(radio(1, 90, 0xE7E7E7E706ULL), item(6, 0.6f));
  const auto packets = b.take();
  ASSERT_EQ(packets.size(), 4u) << "5 poses on dongle 0: 3 packets; 1 on dongle 1";
  std::vector<std::uint8_t> ids;
  for (const auto& [on, packet] : packets) {
    const auto m = crtp::decode<crtp::PackedPose>(packet);
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_LE(m->items.size(), crtp::kMaxPackedPoseItems);
    for (const auto& i : m->items) {
      ids.push_back(i.id);
      EXPECT_EQ(on.device, i.id == 6 ? 1 : 0);
      EXPECT_EQ(on.channel, i.id == 6 ? 90 : 80);
      EXPECT_NEAR(i.position_m[0], 0.1f * i.id, 0.0006f) << "millimetres on the wire";
    }
  }
  EXPECT_EQ(ids, (std::vector<std::uint8_t>{1, 2, 3, 4, 5, 6}));
  EXPECT_TRUE(b.take().empty()) << "a frame's batch is sent once";
}

TEST(PoseBroadcast, RefusesTwoVehiclesAPackedPoseCannotTellApart) {
  // Different addresses, same last byte, one channel: each would take the other's pose. Other dongles count too.
  try {
    check_packed_pose_ids({{3, radio(0, 80, 0xE7E7E7E707ULL)}, {9, radio(1, 80, 0xE7E7E7E807ULL)}});
    FAIL() << "not refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("vehicles 3 and 9"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(check_packed_pose_ids({{3, radio(0, 80, 0xE7E7E7E707ULL)}, {9, radio(0, 90, 0xE7E7E7E807ULL)}}))
      << "another channel is another broadcast";
  EXPECT_NO_THROW(check_packed_pose_ids({{1, radio(0, 80, 0xE7E7E7E701ULL)}, {2, radio(0, 80, 0xE7E7E7E702ULL)}}));
}

TEST(PoseBroadcast, AnItemKeepsTheExternalPosesRateLimitAndRefusals) {
  Params p = test::shipped();
  p.pose_rate_hz = 50.0;
  RadioBridge bridge(p, test::kVehicle);
  int sent = 0;
  for (int k = 0; k < 100; ++k) {
    const std::int64_t t = kT0 + k * 10 * kMs;
    if (const auto i = bridge.on_pose_item(pose_at({0.2, 0, 0.3}, t), t, 0x07)) {
      EXPECT_EQ(i->id, 0x07);
      ++sent;
    }
  }
  EXPECT_EQ(sent, 50);
  RadioBridge far(test::shipped(), test::kVehicle);
  EXPECT_FALSE(far.on_pose_item(pose_at({40.0, 0, 0.3}, kT0), kT0, 1)) << "beyond the packed form's +-32.767 m";
  EXPECT_EQ(far.counters().poses_rejected, 1u);
  EXPECT_TRUE(far.on_pose(pose_at({40.0, 0, 0.3}, kT0), kT0)) << "a float external pose carries it";
}

}  // namespace
}  // namespace pogo::radio_bridge
