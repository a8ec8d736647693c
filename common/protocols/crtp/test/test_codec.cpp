#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "crtp_test_support.hpp"
#include "pogo/crtp/codec.hpp"

namespace pogo::crtp {
namespace {

using test::Bytes;

std::vector<Uplink> uplink_samples() {
  FullStateSetpoint full;
  full.position_m = {0.5f, -0.25f, 1.0f};
  full.attitude = {0, 0, 0, 1};  // exact through compression, so equality holds
  return {RpytSetpoint{1.5f, -2.0f, 10.0f, 30000},
          StopSetpoint{},
          VelocityWorldSetpoint{0.1f, 0.2f, 0.3f, 4.0f},
          ZDistanceSetpoint{1, 2, 3, 0.4f},
          HoverSetpoint{0.1f, 0.2f, 3, 0.4f},
          full,
          PositionSetpoint{1, 2, 3, 45},
          NotifySetpointStop{100},
          ExternalPosition{{1, 2, 3}},
          ExternalPose{{1, 2, 3}, {0, 0, 0, 1}},
          PackedPose{{{3, {1, 2, 3}, {0, 0, 0, 1}}}},
          PackedPosition{{{3, {1, 2, 3}}, {4, {-1, -2, -3}}}},
          LocalizationEmergencyStop{},
          LocalizationEmergencyStopWatchdog{},
          SupervisorArm{true},
          SupervisorRecover{},
          EmergencyStop{},
          EmergencyStopWatchdog{},
          SupervisorInfoRequest{SupervisorQuery::kCanFly},
          LinkEcho{{1, 2, 3}},
          NullPacket{},
          SafelinkRequest{true},
          LinkSourceRequest{},
          ProtocolVersionRequest{},
          FirmwareVersionRequest{},
          DeviceTypeRequest{},
          LogTocInfoRequest{},
          LogTocItemRequest{12},
          LogCreateBlock{1, {LogVariable{VarType::kFloat, 0, 0}, LogVariable{VarType::kUint16, 2, 4}}},
          LogAppendBlock{1, {LogVariable{VarType::kFp16, 7, 3}}},
          LogDeleteBlock{1},
          LogStartBlock{1, 10},
          LogStartBlockV2{1, 10},
          LogStopBlock{1},
          LogReset{},
          ParamTocInfoRequest{},
          ParamTocItemRequest{3},
          ParamReadRequest{3},
          ParamWriteRequest{3, {1, 2}},
          ParamSetByName{"pm", "lowVoltage", 0x06, {0, 0, 0x40, 0x40}},
          ParamGetExtendedType{1},
          ParamPersistentStore{1},
          ParamPersistentGetState{1},
          ParamPersistentClear{1},
          ParamGetDefaultValue{1},
          ParamGetExtendedTypeV2{1},
          ParamGetDefaultValueV2{1},
          MemCountRequest{},
          MemDetailsRequest{3},
          MemReadRequest{0, 16, 5},
          MemWriteRequest{0, 0, {0x30, 0x78}},
          PlatformContinuousWave{false},
          PlatformArmRequest{false},
          PlatformRecoverRequest{},
          PlatformUserNotification{true}};
}

std::vector<Downlink> downlink_samples() {
  RadioLinkStatus status;
  status.uplink_rssi_dbm = -50;
  return {ConsoleText{"hello"},
          LinkEcho{{9, 8, 7}},
          RadioLinkStatus{},
          status,
          SafelinkRequest{true},
          SupervisorInfoReply{SupervisorQuery::kStateBitfield, 0x0003},
          SupervisorInfoReply{SupervisorQuery::kIsTumbled, 1},
          SupervisorArmReply{true, true},
          SupervisorRecoverReply{false, false},
          LinkSourceReply{},
          ProtocolVersionReply{7},
          FirmwareVersionReply{"2024.2"},
          DeviceTypeReply{"CF21"},
          LogTocInfo{15, 0x1234, 16, 128},
          LogTocItem{TocItem{3, 7, "pm", "vbat"}},
          LogTocItem{},
          LogControlReply{6, 1, 0},
          LogData{1, 123456, {1, 2, 3}},
          ParamTocInfo{6, 0x4321},
          ParamTocItem{TocItem{0, 0x08, "stabilizer", "stop"}},
          ParamReadReply{0, 0, {1}},
          ParamReadReply{9, 2, {}},
          ParamWriteReply{0, {1}},
          ParamSetByNameReply{"pm", "x", 2},
          ParamValueUpdated{0, {1}},
          ParamMiscReply<kParamGetExtendedType>{1, {2}},
          ParamMiscReply<kParamPersistentStore>{1, {2}},
          ParamMiscReply<kParamPersistentGetState>{1, {0, 1, 2}},
          ParamMiscReply<kParamPersistentClear>{1, {0}},
          ParamMiscReply<kParamGetDefaultValue>{1, {5}},
          ParamMiscReply<kParamGetExtendedTypeV2>{1, {0, 1}},
          ParamMiscReply<kParamGetDefaultValueV2>{1, {0, 5}},
          MemCountReply{4},
          MemDetailsReply{0, MemDetails{mem_type::kEeprom, 8191, std::vector<std::uint8_t>(8)}},
          MemDetailsReply{9, std::nullopt},
          MemReadReply{0, 0, 0, {0x30, 0x78, 0x42, 0x43}},
          MemReadReply{0, 9000, kMemStatusIo, {}},
          MemWriteReply{2, 0, 0},
          PlatformContinuousWave{true},
          PlatformArmReply{true, std::nullopt},
          PlatformArmReply{true, false},
          PlatformRecoverReply{false, std::nullopt},
          PlatformEmptyReply{},
          UnknownPacket{Packet{8, 1, {0x01, 0x02}}}};
}

TEST(Codec, EveryUplinkMessageComesBackAsItself) {
  const auto samples = uplink_samples();
  ASSERT_EQ(samples.size(), std::variant_size_v<Uplink>) << "one sample per alternative";
  for (const Uplink& sent : samples) {
    const auto packet = encode_uplink(sent);
    ASSERT_TRUE(packet.ok()) << packet.error().message;
    const auto got = decode_uplink(*packet);
    ASSERT_TRUE(got.ok()) << got.error().message;
    EXPECT_EQ(got->index(), sent.index());
    EXPECT_EQ(*got, sent) << "alternative " << sent.index();
  }
}

TEST(Codec, EveryDownlinkMessageComesBackAsItself) {
  for (const Downlink& sent : downlink_samples()) {
    const auto packet = encode_downlink(sent);
    ASSERT_TRUE(packet.ok()) << packet.error().message;
    const auto got = decode_downlink(*packet);
    ASSERT_TRUE(got.ok()) << got.error().message;
    EXPECT_EQ(*got, sent) << "alternative " << sent.index();
  }
}

TEST(Codec, TheGoldenPacketsDecodeAsTheRightCommand) {
  const auto rpyt = decode_uplink(test::packet_of({0x3C, 0x00, 0x00, 0xC0, 0x3F, 0x00, 0x00, 0x00, 0x40, 0x00, 0x00,
                                                   0x20, 0x41, 0x30, 0x75}));
  ASSERT_TRUE(rpyt.ok());
  ASSERT_TRUE(std::holds_alternative<RpytSetpoint>(*rpyt));
  EXPECT_EQ(std::get<RpytSetpoint>(*rpyt).pitch_deg, -2.0f);
  const auto null = decode_uplink(test::packet_of({0xFF}));
  ASSERT_TRUE(null.ok());
  EXPECT_TRUE(std::holds_alternative<NullPacket>(*null));
  const auto safelink = decode_uplink(test::packet_of({0xFF, 0x05, 0x01}));
  ASSERT_TRUE(safelink.ok());
  EXPECT_TRUE(std::holds_alternative<SafelinkRequest>(*safelink));
  const auto estop = decode_uplink(test::packet_of({0x9D, 0x03}));
  ASSERT_TRUE(estop.ok());
  EXPECT_TRUE(std::holds_alternative<EmergencyStop>(*estop));
  const auto ack = decode_downlink(test::packet_of({0xF7}));
  ASSERT_TRUE(ack.ok());
  EXPECT_TRUE(std::holds_alternative<RadioLinkStatus>(*ack));
}

TEST(Codec, UnknownAndMalformedUplinks) {
  EXPECT_EQ(decode_uplink(test::packet_of({0x2C, 0x00})).error().code, proto::Errc::kUnknownType)
      << "the param TOC's v1 item command";
  EXPECT_EQ(decode_uplink(test::packet_of({0x7C, 0x01, 0, 0})).error().code, proto::Errc::kUnknownType)
      << "legacy velocity type";
  EXPECT_EQ(decode_uplink(test::packet_of({0x7C})).error().code, proto::Errc::kUnknownType) << "no type byte";
  EXPECT_EQ(decode_uplink(test::packet_of({0x3C, 0x00})).error().code, proto::Errc::kTruncated);
  EXPECT_EQ(decode_uplink(test::packet_of({0xFF, 0x07})).error().code, proto::Errc::kOversized)
      << "not a null packet, not Safelink";
  EXPECT_EQ(decode_uplink(test::packet_of({0x4C, 0x00})).error().code, proto::Errc::kUnknownType)
      << "the memory port's info version command (no firmware answers it)";
  EXPECT_EQ(decode_uplink(Packet{16, 0, {}}).error().code, proto::Errc::kBadValue);
  EXPECT_EQ(decode_uplink(Packet{3, 4, {}}).error().code, proto::Errc::kBadValue);
  EXPECT_EQ(decode_uplink(Packet{15, 0, Bytes(31, 0)}).error().code, proto::Errc::kOversized);
}

TEST(Codec, UnmodelledDownlinkIsUnknownButMalformedIsAnError) {
  const auto hl = decode_downlink(test::packet_of({0x8C, 0x01, 0x02, 0x03}));
  ASSERT_TRUE(hl.ok());
  ASSERT_TRUE(std::holds_alternative<UnknownPacket>(*hl));
  EXPECT_EQ(std::get<UnknownPacket>(*hl).packet, (Packet{8, 0, {0x01, 0x02, 0x03}})) << "the high-level commander";
  EXPECT_EQ(decode_downlink(test::packet_of({0x4E, 0x01, 0x02, 0x03})).error().code, proto::Errc::kTruncated)
      << "the memory port now is modelled: a write reply needs its whole address";
  EXPECT_EQ(decode_downlink(test::packet_of({0x5E, 0x01, 0x02, 0x03})).error().code, proto::Errc::kTruncated)
      << "log data now is modelled: a 2-byte timestamp is malformed";
  EXPECT_EQ(decode_downlink(test::packet_of({0x9D, 0x85, 0x00})).error().code, proto::Errc::kUnknownType);
  EXPECT_EQ(decode_downlink(test::packet_of({0x9D, 0x81})).error().code, proto::Errc::kTruncated);
  EXPECT_EQ(decode_downlink(test::packet_of({0xF3, 0x09})).error().code, proto::Errc::kBadValue);
  EXPECT_EQ(encode(UnknownPacket{Packet{5, 0, Bytes(31, 0)}}).error().code, proto::Errc::kOversized);
}

bool has_compressed_quaternion(const Uplink& m) {
  return std::holds_alternative<FullStateSetpoint>(m) || std::holds_alternative<PackedPose>(m);
}

// Random headers and payloads, plus valid packets with bytes flipped: decoding must never throw or
// crash, and whatever decodes must re-encode and decode to itself (modulo the 1-LSB freedom of
// re-compressing a quaternion, and RPYT thrust above 60000 that decodes but may not be sent).
TEST(Codec, GarbageNeverBreaksTheDecoders) {
  std::mt19937 rng(12345);
  std::vector<Packet> valid;
  for (const auto& m : uplink_samples()) valid.push_back(*encode_uplink(m));
  for (const auto& m : downlink_samples()) valid.push_back(*encode_downlink(m));
  int decoded_up = 0;
  int decoded_down = 0;
  for (int n = 0; n < 200000; ++n) {
    Packet p;
    if (n % 2 == 0) {
      p = valid[rng() % valid.size()];
      const int flips = 1 + static_cast<int>(rng() % 3);
      for (int f = 0; f < flips && !p.payload.empty(); ++f) {
        p.payload[rng() % p.payload.size()] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
      }
      if (rng() % 4 == 0 && !p.payload.empty()) p.payload.pop_back();
      if (rng() % 4 == 0 && p.payload.size() < kMaxPayload) p.payload.push_back(static_cast<std::uint8_t>(rng()));
    } else {
      const std::uint8_t header = static_cast<std::uint8_t>(rng());
      p.port = static_cast<std::uint8_t>(header >> 4);
      p.channel = static_cast<std::uint8_t>(header & 3);
      p.payload.resize(rng() % (kMaxPayload + 1));
      for (auto& b : p.payload) b = static_cast<std::uint8_t>(rng());
    }
    const auto up = decode_uplink(p);
    if (up.ok()) {
      ++decoded_up;
      const auto again = encode_uplink(*up);
      if (!again.ok()) {
        ASSERT_TRUE(std::holds_alternative<RpytSetpoint>(*up)) << again.error().message;
        ASSERT_GT(std::get<RpytSetpoint>(*up).thrust, kRpytMaxThrust);
      } else {
        const auto twice = decode_uplink(*again);
        ASSERT_TRUE(twice.ok()) << twice.error().message;
        if (!has_compressed_quaternion(*up)) {
          ASSERT_EQ(*twice, *up);
        }
      }
    }
    const auto down = decode_downlink(p);
    if (down.ok()) {
      ++decoded_down;
      const auto again = encode_downlink(*down);
      ASSERT_TRUE(again.ok()) << again.error().message;
      const auto twice = decode_downlink(*again);
      ASSERT_TRUE(twice.ok());
      ASSERT_EQ(*twice, *down);
    }
  }
  EXPECT_GT(decoded_up, 1000) << "the mutations should keep many packets valid";
  EXPECT_GT(decoded_down, 1000);
}

}  // namespace
}  // namespace pogo::crtp
