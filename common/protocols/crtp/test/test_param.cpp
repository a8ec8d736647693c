// Param read, write and misc commands: golden vectors in the firmware's param_logic.c layouts.
#include <gtest/gtest.h>

#include "crtp_test_support.hpp"
#include "pogo/crtp/param.hpp"
#include "pogo/crtp/platform.hpp"

namespace pogo::crtp {
namespace {

using test::Bytes;

// Read (2 << 4) | 0x0C | 1 = 0x2D, write 0x2E, misc 0x2F.
TEST(Param, ReadAndWriteGoldenVectors) {
  EXPECT_EQ(test::wire_of(ParamReadRequest{0x0105}), (Bytes{0x2D, 0x05, 0x01}));
  EXPECT_EQ(test::wire_of(ParamReadReply{5, 0, {0x00, 0x00, 0x80, 0x3F}}), (Bytes{0x2D, 0x05, 0x00, 0x00, 0x00, 0x00, 0x80, 0x3F}));
  EXPECT_EQ(test::wire_of(ParamReadReply{5, errc::kNoEntry, {}}), (Bytes{0x2D, 0x05, 0x00, 0x02}));
  EXPECT_EQ(test::round_trip(ParamReadReply{5, errc::kNoEntry, {}}).status, errc::kNoEntry);
  EXPECT_EQ(test::decode_error<ParamReadReply>({0x2D, 0x05, 0x00, 0x02, 0x01}), proto::Errc::kOversized);
  EXPECT_EQ(test::decode_error<ParamReadReply>({0x2D, 0x05, 0x00, 0x00}), proto::Errc::kBadValue) << "no value";
  EXPECT_EQ(test::encode_error(ParamReadReply{5, errc::kNoEntry, {1}}), proto::Errc::kBadValue);
  const ParamWriteRequest w{9, {0x10, 0x27}};
  EXPECT_EQ(test::wire_of(w), (Bytes{0x2E, 0x09, 0x00, 0x10, 0x27}));
  EXPECT_EQ(test::round_trip(w), w);
  EXPECT_EQ(test::encode_error(ParamWriteRequest{9, Bytes(9, 0)}), proto::Errc::kBadValue);
  EXPECT_TRUE(write_accepted(w, ParamWriteReply{9, {0x10, 0x27}}));
  EXPECT_FALSE(write_accepted(w, ParamWriteReply{9, {errc::kNoEntry}})) << "the refusal of an unknown id";
}

TEST(Param, MiscGoldenVectors) {
  const ParamSetByName set{"pm", "lowVoltage", param_type::kFloat32, {0x00, 0x00, 0x40, 0x40}};
  EXPECT_EQ(test::wire_of(set), (Bytes{0x2F, 0x00, 'p', 'm', 0, 'l', 'o', 'w', 'V', 'o', 'l', 't', 'a', 'g', 'e', 0, 0x06,
                                       0x00, 0x00, 0x40, 0x40}));
  EXPECT_EQ(test::round_trip(set), set);
  EXPECT_EQ(test::wire_of(ParamSetByNameReply{"pm", "x", errc::kAccess}), (Bytes{0x2F, 0x00, 'p', 'm', 0, 'x', 0, 0x0D}));
  EXPECT_EQ(test::wire_of(ParamValueUpdated{3, {0x01}}), (Bytes{0x2F, 0x01, 0x03, 0x00, 0x01}));
  EXPECT_EQ(test::wire_of(ParamGetExtendedType{3}), (Bytes{0x2F, 0x02, 0x03, 0x00}));
  EXPECT_EQ(test::wire_of(ParamMiscReply<kParamGetExtendedType>{3, {kParamExtendedPersistent}}), (Bytes{0x2F, 0x02, 0x03, 0x00, 0x01}));
  EXPECT_EQ(test::wire_of(ParamPersistentStore{3}), (Bytes{0x2F, 0x03, 0x03, 0x00}));
  EXPECT_EQ(test::wire_of(ParamGetExtendedTypeV2{3}), (Bytes{0x2F, 0x07, 0x03, 0x00}));
  EXPECT_EQ(test::wire_of(ParamMiscReply<kParamGetDefaultValueV2>{3, {0x00, 0x20}}), (Bytes{0x2F, 0x08, 0x03, 0x00, 0x00, 0x20}));
  EXPECT_EQ(test::decode_error<ParamSetByName>({0x2F, 0x00, 'p', 'm', 0, 'x'}), proto::Errc::kTruncated) << "no NUL";
  EXPECT_EQ(test::decode_error<ParamMiscReply<kParamPersistentStore>>({0x2F, 0x03, 0x03, 0x00}), proto::Errc::kTruncated);
}

TEST(Platform, VersionHandshakeGoldenVectors) {
  // cflib: port 15 channel 1 (0xFD), then port 13 channel 1 (0xDD) command 0.
  EXPECT_EQ(test::wire_of(LinkSourceRequest{}), (Bytes{0xFD, 0x00}));
  Bytes source{0xFD, 'B', 'i', 't', 'c', 'r', 'a', 'z', 'e', ' ', 'C', 'r', 'a', 'z', 'y', 'f', 'l', 'i', 'e'};
  source.resize(1 + kLinkSourceBytes, 0x00);  // crtpservice.c sends the whole 30-byte buffer
  EXPECT_EQ(test::wire_of(LinkSourceReply{}), source);
  EXPECT_EQ(test::wire_of(ProtocolVersionRequest{}), (Bytes{0xDD, 0x00}));
  EXPECT_EQ(test::wire_of(ProtocolVersionReply{kTocV2ProtocolVersion}), (Bytes{0xDD, 0x00, 0x04, 0x00, 0x00, 0x00}));
  EXPECT_EQ(test::round_trip(FirmwareVersionReply{"2024.2 (pogo emulator)"}).text, "2024.2 (pogo emulator)");
  EXPECT_EQ(test::decode_error<ProtocolVersionReply>({0xDD, 0x00, 0x04}), proto::Errc::kTruncated);
}

TEST(Codec, LogAndParamTrafficDecodesInBothDirections) {
  const auto up = decode_uplink(test::packet_of({0x5D, 0x03, 0x03, 0x0A}));
  ASSERT_TRUE(up.ok()) << up.error().message;
  EXPECT_TRUE(std::holds_alternative<LogStartBlock>(*up));
  const auto down = decode_downlink(test::packet_of({0x5D, 0x03, 0x03, 0x00}));
  ASSERT_TRUE(down.ok());
  EXPECT_TRUE(std::holds_alternative<LogControlReply>(*down)) << "the same bytes are a reply downlink";
  const auto data = decode_downlink(test::packet_of({0x5E, 0x01, 0x00, 0x00, 0x00, 0x2A}));
  ASSERT_TRUE(data.ok());
  EXPECT_EQ(std::get<LogData>(*data).values, (Bytes{0x2A}));
  EXPECT_TRUE(std::holds_alternative<ParamReadRequest>(*decode_uplink(test::packet_of({0x2D, 0x05, 0x00}))));
  EXPECT_TRUE(std::holds_alternative<ParamTocItem>(*decode_downlink(test::packet_of({0x2C, 0x02}))));
  EXPECT_FALSE(decode_uplink(test::packet_of({0x5D, 0x09, 0x03})).ok()) << "no control command 9";
}

}  // namespace
}  // namespace pogo::crtp
