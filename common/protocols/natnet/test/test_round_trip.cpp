// encode -> decode returns the same value, for every message and every bitstream.
#include <gtest/gtest.h>

#include "param_name.hpp"
#include "pogo/natnet/dispatch.hpp"

namespace pogo::natnet {
namespace {

class RoundTrip : public ::testing::TestWithParam<Bitstream> {};

FrameOfData sample_frame(Bitstream v) {
  FrameOfData f;
  f.frame_number = 987654;
  f.rigid_bodies.push_back(RigidBody{1, {0.1f, 0.2f, 0.3f}, {0.0f, 0.0f, 0.38268343f, 0.9238795f}, 0.0004f, 1});
  f.rigid_bodies.push_back(RigidBody{42, {-1.0f, 5.5f, 2.25f}, {0.5f, 0.5f, 0.5f, 0.5f}, 0.0f, 0});
  f.timing = FrameTiming{0x11223344, 2, 3600.125, 111, 222, 333, 0, 0};
  if (has_precision_timestamp(v)) {
    f.timing.precision_timestamp_s = 1'234'567'890;
    f.timing.precision_timestamp_fraction = 42;
  }
  f.params = kFrameRecording | kFrameModelsChanged;
  f.end_of_data = 0;
  return f;
}

ModelDef sample_model(Bitstream v) {
  const bool names = has_marker_names_in_descriptions(v);
  ModelDef m;
  m.rigid_bodies.push_back(RigidBodyDescription{
      "cf1", 1, -1, {0, 0, 0}, {{{0.02f, 0, 0}, 0, names ? "m1" : ""}, {{0, 0.02f, 0}, 3, names ? "m2" : ""}}});
  m.rigid_bodies.push_back(RigidBodyDescription{"pogo", 2, 1, {0, -0.05f, 0}, {}});
  return m;
}

template <class T, class Decode>
void expect_round_trip(const T& value, Decode decode) {
  const auto bytes = encode(value);
  ASSERT_TRUE(bytes) << bytes.error().message;
  const auto back = decode(*bytes);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(*back, value);
  const auto again = encode(*back);
  EXPECT_EQ(*again, *bytes);
}

TEST_P(RoundTrip, Frame) {
  const Bitstream v = GetParam();
  const FrameOfData f = sample_frame(v);
  const auto bytes = encode(f, v);
  ASSERT_TRUE(bytes) << bytes.error().message;
  EXPECT_EQ(*decode_frame(*bytes, v), f);
  const auto any = decode_server_message(*bytes, v);
  ASSERT_TRUE(any);
  EXPECT_EQ(std::get<FrameOfData>(*any), f);
}

TEST_P(RoundTrip, EmptyFrame) {
  const Bitstream v = GetParam();
  const FrameOfData f;
  EXPECT_EQ(*decode_frame(*encode(f, v), v), f);
}

TEST_P(RoundTrip, ModelDef) {
  const Bitstream v = GetParam();
  const ModelDef m = sample_model(v);
  const auto bytes = encode(m, v);
  ASSERT_TRUE(bytes) << bytes.error().message;
  EXPECT_EQ(*decode_model_def(*bytes, v), m);
  EXPECT_EQ(std::get<ModelDef>(*decode_server_message(*bytes, v)), m);
}

TEST_P(RoundTrip, ServerMessagesThroughTheDispatcher) {
  const Bitstream v = GetParam();
  ServerInfo s;
  s.app_name = "Motive";
  s.app_version = {3, 1, 0, 4};
  s.natnet_version = version_bytes(v);
  s.high_res_clock_frequency_hz = 10'000'000;
  s.data_port = 1511;
  s.is_multicast = true;
  expect_round_trip(s, [](const Bytes& b) { return decode_server_info(b); });
  EXPECT_EQ(std::get<ServerInfo>(*decode_server_message(*encode(s), v)), s);
  EXPECT_EQ(*s.bitstream(), v);

  expect_round_trip(MessageString{"Bitstream,4.1"}, [](const Bytes& b) { return decode_message_string(b); });
  expect_round_trip(MessageString{""}, [](const Bytes& b) { return decode_message_string(b); });
  expect_round_trip(UnrecognizedRequest{}, [](const Bytes& b) { return decode_unrecognized_request(b); });
  EXPECT_TRUE(std::holds_alternative<UnrecognizedRequest>(*decode_server_message(*encode(UnrecognizedRequest{}), v)));
}

TEST_P(RoundTrip, ClientMessages) {
  ConnectRequest c;
  c.client_name = "PogoDrone";
  c.client_app_version = {1, 2, 3, 4};
  c.client_natnet_version = {4, 1, 0, 0};
  c.subscribed_data_only = true;
  c.requested_bitstream = version_bytes(GetParam());
  expect_round_trip(c, [](const Bytes& b) { return decode_connect(b); });
  expect_round_trip(ModelDefRequest{}, [](const Bytes& b) { return decode_model_def_request(b); });
  expect_round_trip(ModelDefRequest{0x2}, [](const Bytes& b) { return decode_model_def_request(b); });
  expect_round_trip(FrameRequest{}, [](const Bytes& b) { return decode_frame_request(b); });
  expect_round_trip(KeepAlive{}, [](const Bytes& b) { return decode_keep_alive(b); });
  expect_round_trip(Disconnect{}, [](const Bytes& b) { return decode_disconnect(b); });

  EXPECT_EQ(std::get<ConnectRequest>(*decode_client_message(*encode(c))), c);
  EXPECT_EQ(std::get<ModelDefRequest>(*decode_client_message(*encode(ModelDefRequest{0x2}))), ModelDefRequest{0x2});
  EXPECT_TRUE(std::holds_alternative<FrameRequest>(*decode_client_message(*encode(FrameRequest{}))));
  EXPECT_TRUE(std::holds_alternative<KeepAlive>(*decode_client_message(*encode(KeepAlive{}))));
  EXPECT_TRUE(std::holds_alternative<Disconnect>(*decode_client_message(*encode(Disconnect{}))));
}

TEST_P(RoundTrip, LongestNamesAndTheMostRigidBodiesThatFit) {
  const Bitstream v = GetParam();
  ModelDef m;
  m.rigid_bodies.push_back(RigidBodyDescription{std::string(kMaxNameLength, 'x'), 1, -1, {}, {}});
  EXPECT_EQ(*decode_model_def(*encode(m, v), v), m);

  FrameOfData f;
  // 65535 bytes hold the fixed parts plus 1720 rigid bodies of 38 bytes.
  f.rigid_bodies.resize(1720);
  const auto bytes = encode(f, v);
  ASSERT_TRUE(bytes) << bytes.error().message;
  EXPECT_EQ(decode_frame(*bytes, v)->rigid_bodies.size(), 1720u);
}

INSTANTIATE_TEST_SUITE_P(AllBitstreams, RoundTrip, ::testing::ValuesIn(kAllBitstreams), test::bitstream_param_name);

}  // namespace
}  // namespace pogo::natnet
