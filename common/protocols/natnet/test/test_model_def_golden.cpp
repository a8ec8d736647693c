// MODELDEF and the control messages against wire images written by hand from the documented layouts.
#include <gtest/gtest.h>

#include "golden.hpp"
#include "param_name.hpp"
#include "pogo/natnet/model_def.hpp"
#include "pogo/natnet/requests.hpp"

namespace pogo::natnet {
namespace {

class ModelDefGolden : public ::testing::TestWithParam<Bitstream> {};

TEST_P(ModelDefGolden, KeepsRigidBodiesAndSkipsTheRest) {
  const Bitstream v = GetParam();
  const auto m = decode_model_def(test::golden_model_def(v), v);
  ASSERT_TRUE(m) << m.error().message;
  ASSERT_EQ(m->rigid_bodies.size(), 1u);
  EXPECT_EQ(m->skipped_descriptions, has_byte_counts(v) ? 7u : 5u);

  const RigidBodyDescription& d = m->rigid_bodies[0];
  EXPECT_EQ(d.name, "drone");
  EXPECT_EQ(d.id, 1);
  EXPECT_EQ(d.parent_id, -1);
  EXPECT_EQ(d.offset_m, (Vec3{0.0f, 0.1f, 0.0f}));
  ASSERT_EQ(d.markers.size(), 2u);
  EXPECT_EQ(d.markers[0].offset_m, (Vec3{0.01f, 0.0f, 0.0f}));
  EXPECT_EQ(d.markers[1].offset_m, (Vec3{-0.01f, 0.0f, 0.02f}));
  EXPECT_EQ(d.markers[0].active_label, 0);
  EXPECT_EQ(d.markers[1].active_label, 17);
  EXPECT_EQ(d.markers[0].name, has_marker_names_in_descriptions(v) ? "a" : "");
  EXPECT_EQ(d.markers[1].name, has_marker_names_in_descriptions(v) ? "b" : "");
  EXPECT_EQ(m->find(1), &m->rigid_bodies[0]);
  EXPECT_EQ(m->find(2), nullptr);
}

TEST_P(ModelDefGolden, EncoderWritesTheDocumentedRigidBody) {
  const Bitstream v = GetParam();
  const bool names = has_marker_names_in_descriptions(v);
  test::Golden g;
  g.i32(1).i32(1);
  if (has_byte_counts(v)) g.i32(names ? 66 : 62);
  g.str("drone").i32(1).i32(-1).floats({0.0f, 0.1f, 0.0f}).i32(2);
  g.floats({0.01f, 0.0f, 0.0f}).floats({-0.01f, 0.0f, 0.02f}).i32(0).i32(17);
  if (names) g.str("a").str("b");

  ModelDef m;
  m.rigid_bodies.push_back(RigidBodyDescription{
      "drone", 1, -1, {0.0f, 0.1f, 0.0f}, {{{0.01f, 0.0f, 0.0f}, 0, "a"}, {{-0.01f, 0.0f, 0.02f}, 17, "b"}}});
  const auto encoded = encode(m, v);
  ASSERT_TRUE(encoded) << encoded.error().message;
  EXPECT_EQ(*encoded, g.message(MessageId::kModelDef));
}

INSTANTIATE_TEST_SUITE_P(AllBitstreams, ModelDefGolden, ::testing::ValuesIn(kAllBitstreams),
                         test::bitstream_param_name);

TEST(ControlGolden, ServerInfo) {
  const Bytes golden = test::golden_server_info();
  EXPECT_EQ(golden.size(), kHeaderBytes + kServerInfoPayloadBytes);
  const auto s = decode_server_info(golden);
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s->app_name, "Motive");
  EXPECT_EQ(s->app_version, (VersionBytes{3, 1, 0, 0}));
  EXPECT_EQ(s->natnet_version, (VersionBytes{4, 1, 0, 0}));
  EXPECT_EQ(s->high_res_clock_frequency_hz, 10'000'000u);
  EXPECT_EQ(s->data_port, 1511);
  EXPECT_FALSE(s->is_multicast);
  EXPECT_EQ(s->multicast_group, (std::array<std::uint8_t, 4>{239, 255, 42, 99}));
  EXPECT_EQ(*s->bitstream(), Bitstream::k4_1);
  EXPECT_EQ(*encode(*s), golden);
}

TEST(ControlGolden, ConnectAsTheCppSdkSendsIt) {
  const Bytes golden = test::golden_connect();
  EXPECT_EQ(golden.size(), kHeaderBytes + kConnectPayloadBytes);
  ConnectRequest c;
  c.client_name = "PogoDrone";
  c.requested_bitstream = {4, 1, 0, 0};
  EXPECT_EQ(*encode(c), golden);
  EXPECT_EQ(*decode_connect(golden), c);
}

TEST(ControlGolden, ConnectAsThePythonSdkAndOlderClientsSendIt) {
  // Python SDK 4.x: "Ping" in the name, bitstream at bytes 265..268, 271 payload bytes.
  test::Golden python;
  python.str("Ping").zeros(256 - 5).zeros(8).u8(0).raw({4, 1, 0, 0}).zeros(2);
  const auto p = decode_connect(python.message(MessageId::kConnect));
  ASSERT_TRUE(p) << p.error().message;
  EXPECT_EQ(p->client_name, "Ping");
  EXPECT_EQ(p->requested_bitstream, (VersionBytes{4, 1, 0, 0}));

  const Bytes empty{0, 0, 0, 0};
  EXPECT_EQ(*decode_connect(empty), ConnectRequest{});

  test::Golden legacy;  // 3.x clients: NAT_PING with the string "Ping"
  legacy.str("Ping");
  EXPECT_EQ(decode_connect(legacy.message(MessageId::kConnect))->client_name, "Ping");
}

TEST(ControlGolden, EmptyRequests) {
  EXPECT_EQ(*encode(KeepAlive{}), (Bytes{10, 0, 0, 0}));
  EXPECT_EQ(*encode(Disconnect{}), (Bytes{9, 0, 0, 0}));
  EXPECT_EQ(*encode(FrameRequest{}), (Bytes{6, 0, 0, 0}));
  EXPECT_EQ(*encode(UnrecognizedRequest{}), (Bytes{100, 0, 0, 0}));
  EXPECT_EQ(*encode(ModelDefRequest{}), (Bytes{4, 0, 0, 0}));
  EXPECT_EQ(*encode(ModelDefRequest{0x3}), (Bytes{4, 0, 4, 0, 3, 0, 0, 0}));
  EXPECT_EQ(*encode(MessageString{"hi"}), (Bytes{8, 0, 3, 0, 'h', 'i', 0}));
}

}  // namespace
}  // namespace pogo::natnet
