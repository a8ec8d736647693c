#include <gtest/gtest.h>

#include <string>

#include "crtp_test_support.hpp"
#include "pogo/crtp/console.hpp"
#include "pogo/crtp/link.hpp"
#include "pogo/crtp/link_quality.hpp"
#include "pogo/crtp/supervisor.hpp"

namespace pogo::crtp {
namespace {

using test::Bytes;

// Supervisor commands: header (9 << 4) | 0x0C | 1 = 0x9D, command byte, arguments.
TEST(Supervisor, CommandGoldenVectors) {
  EXPECT_EQ(test::wire_of(SupervisorArm{true}), (Bytes{0x9D, 0x01, 0x01}));
  EXPECT_EQ(test::wire_of(SupervisorArm{false}), (Bytes{0x9D, 0x01, 0x00}));
  EXPECT_EQ(test::wire_of(SupervisorRecover{}), (Bytes{0x9D, 0x02}));
  EXPECT_EQ(test::wire_of(EmergencyStop{}), (Bytes{0x9D, 0x03}));
  EXPECT_EQ(test::wire_of(EmergencyStopWatchdog{}), (Bytes{0x9D, 0x04}));
  EXPECT_EQ(test::wire_of(SupervisorInfoRequest{SupervisorQuery::kStateBitfield}), (Bytes{0x9C, 0x0C}));
  EXPECT_EQ(test::wire_of(SupervisorInfoRequest{SupervisorQuery::kIsFlying}), (Bytes{0x9C, 0x05}));
}

TEST(Supervisor, CommandsRoundTripAndRejectGarbage) {
  EXPECT_EQ(test::round_trip(SupervisorArm{false}), SupervisorArm{false});
  EXPECT_EQ(test::round_trip(SupervisorArm{true}), SupervisorArm{true});
  EXPECT_EQ(test::round_trip(EmergencyStop{}), EmergencyStop{});
  EXPECT_EQ(test::round_trip(SupervisorInfoRequest{SupervisorQuery::kIsCrashed}).query, SupervisorQuery::kIsCrashed);
  EXPECT_EQ(test::decode_error<SupervisorArm>({0x9D, 0x01}), proto::Errc::kTruncated);
  EXPECT_EQ(test::decode_error<SupervisorArm>({0x9D, 0x01, 0x02}), proto::Errc::kBadValue);
  EXPECT_EQ(test::decode_error<SupervisorArm>({0x9C, 0x01, 0x01}), proto::Errc::kUnknownType) << "channel 0 is info";
  EXPECT_EQ(test::decode_error<EmergencyStop>({0x9D, 0x03, 0x00}), proto::Errc::kOversized);
  EXPECT_EQ(test::decode_error<EmergencyStopWatchdog>({0x9D, 0x03}), proto::Errc::kUnknownType);
  EXPECT_EQ(test::decode_error<SupervisorInfoRequest>({0x9C, 0x00}), proto::Errc::kBadValue);
  EXPECT_EQ(test::decode_error<SupervisorInfoRequest>({0x9C, 0x0D}), proto::Errc::kBadValue);
  EXPECT_EQ(test::decode_error<SupervisorInfoRequest>({0x9C, 0x8C}), proto::Errc::kBadValue) << "that is a reply";
  EXPECT_EQ(test::encode_error(SupervisorInfoRequest{static_cast<SupervisorQuery>(0x42)}), proto::Errc::kBadValue);
}

TEST(Supervisor, Replies) {
  // crtp_supervisor.c: the command byte with bit 7 set, then the answer.
  EXPECT_EQ(test::wire_of(SupervisorArmReply{true, true}), (Bytes{0x9D, 0x81, 0x01, 0x01}));
  EXPECT_EQ(test::wire_of(SupervisorRecoverReply{true, false}), (Bytes{0x9D, 0x82, 0x01, 0x00}));
  EXPECT_EQ(test::wire_of(SupervisorInfoReply{SupervisorQuery::kStateBitfield, 0x041B}), (Bytes{0x9C, 0x8C, 0x1B, 0x04}));
  EXPECT_EQ(test::wire_of(SupervisorInfoReply{SupervisorQuery::kIsArmed, 1}), (Bytes{0x9C, 0x82, 0x01}));
  const auto bits = decode<SupervisorInfoReply>(test::packet_of({0x9C, 0x8C, 0x1B, 0x04}));
  ASSERT_TRUE(bits.ok());
  EXPECT_TRUE(bits->value & supervisor_bit(SupervisorQuery::kCanBeArmed));
  EXPECT_TRUE(bits->value & supervisor_bit(SupervisorQuery::kIsArmed));
  EXPECT_TRUE(bits->value & supervisor_bit(SupervisorQuery::kIsFlying));
  EXPECT_FALSE(bits->value & supervisor_bit(SupervisorQuery::kIsTumbled));
  EXPECT_TRUE(bits->value & supervisor_bit(SupervisorQuery::kHlControlDisabled));
  EXPECT_EQ(test::round_trip(SupervisorInfoReply{SupervisorQuery::kIsLocked, 0}).query, SupervisorQuery::kIsLocked);
  EXPECT_EQ(test::encode_error(SupervisorInfoReply{SupervisorQuery::kIsLocked, 2}), proto::Errc::kOutOfRange);
  EXPECT_EQ(test::decode_error<SupervisorInfoReply>({0x9C, 0x8C, 0x1B}), proto::Errc::kTruncated);
  EXPECT_EQ(test::decode_error<SupervisorInfoReply>({0x9C, 0x85, 0x02}), proto::Errc::kBadValue);
  EXPECT_EQ(test::decode_error<SupervisorInfoReply>({0x9C, 0x0C, 0x00, 0x00}), proto::Errc::kBadValue);
  EXPECT_EQ(test::decode_error<SupervisorArmReply>({0x9D, 0x81, 0x01}), proto::Errc::kTruncated);
}

TEST(Link, NullPacketIsTheSingleByteFF) {
  EXPECT_EQ(test::wire_of(NullPacket{}), (Bytes{0xFF}));
  EXPECT_TRUE(is_null(*encode(NullPacket{})));
  EXPECT_TRUE(decode<NullPacket>(null_packet()).ok());
  EXPECT_EQ(test::decode_error<NullPacket>({0xFF, 0x00}), proto::Errc::kOversized);
  EXPECT_EQ(test::decode_error<NullPacket>({0xF0}), proto::Errc::kUnknownType);
}

TEST(Link, EchoCarriesAnyPayloadUpToTheLimit) {
  const LinkEcho ping{{0x00, 1, 2, 3, 4, 5, 6, 7, 8}};
  EXPECT_EQ(test::wire_of(ping), (Bytes{0xFC, 0x00, 1, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(test::round_trip(ping), ping);
  EXPECT_EQ(test::round_trip(LinkEcho{}), LinkEcho{});
  EXPECT_EQ(test::round_trip(LinkEcho{Bytes(30, 0xAB)}).data.size(), 30u);
  EXPECT_EQ(test::encode_error(LinkEcho{Bytes(31, 0)}), proto::Errc::kOversized);
}

TEST(Link, Safelink) {
  EXPECT_EQ(test::wire_of(SafelinkRequest{true}), (Bytes{0xFF, 0x05, 0x01}));
  EXPECT_EQ(test::round_trip(SafelinkRequest{false}), SafelinkRequest{false});
  EXPECT_EQ(test::decode_error<SafelinkRequest>({0xFF, 0x05, 0x07}), proto::Errc::kBadValue);
}

TEST(RadioLinkStatus, EmptyAckAndItsOptionalFields) {
  const auto plain = decode<RadioLinkStatus>(test::packet_of({0xF3}));
  ASSERT_TRUE(plain.ok());
  EXPECT_FALSE(plain->uplink_rssi_dbm);
  EXPECT_FALSE(plain->battery_mv);
  // The downlink toggle bit (0x04) may be set; it is not part of the CRTP channel.
  const auto rssi = decode<RadioLinkStatus>(test::packet_of({0xF7, 0x01, 0x40}));
  ASSERT_TRUE(rssi.ok());
  EXPECT_EQ(rssi->uplink_rssi_dbm, -64);
  const auto both = decode<RadioLinkStatus>(test::packet_of({0xF3, 0x01, 0x2A, 0x02, 0x10, 0x0E, 0x00, 0x00}));
  ASSERT_TRUE(both.ok());
  EXPECT_EQ(both->uplink_rssi_dbm, -42);
  EXPECT_EQ(both->battery_mv, 3600u);
  EXPECT_EQ(test::wire_of(*both), (Bytes{0xFF, 0x01, 0x2A, 0x02, 0x10, 0x0E, 0x00, 0x00}));
  EXPECT_EQ(test::round_trip(*both), *both);
}

TEST(RadioLinkStatus, RejectsWhatItCannotParse) {
  EXPECT_EQ(test::decode_error<RadioLinkStatus>({0xF3, 0x01}), proto::Errc::kTruncated);
  EXPECT_EQ(test::decode_error<RadioLinkStatus>({0xF3, 0x03, 0x00}), proto::Errc::kBadValue);
  EXPECT_EQ(test::decode_error<RadioLinkStatus>({0xF3, 0x01, 0x20, 0x01, 0x20}), proto::Errc::kBadValue);
  EXPECT_EQ(test::decode_error<RadioLinkStatus>({0xF3, 0x02, 0x10, 0x0E}), proto::Errc::kTruncated);
  RadioLinkStatus too_strong;
  too_strong.uplink_rssi_dbm = 3;
  EXPECT_EQ(test::encode_error(too_strong), proto::Errc::kOutOfRange);
  too_strong.uplink_rssi_dbm = -256;
  EXPECT_EQ(test::encode_error(too_strong), proto::Errc::kOutOfRange);
}

TEST(Console, TextUpToThirtyBytes) {
  const ConsoleText hello{"SYS: Crazyflie 2.1 is up\n"};
  const Bytes wire = test::wire_of(hello);
  ASSERT_FALSE(wire.empty());
  EXPECT_EQ(wire[0], 0x0C);
  EXPECT_EQ(std::string(wire.begin() + 1, wire.end()), hello.text);
  EXPECT_EQ(test::round_trip(hello), hello);
  EXPECT_EQ(test::round_trip(ConsoleText{std::string("\xE2\x82", 2)}).text.size(), 2u) << "half a UTF-8 sequence";
  EXPECT_EQ(test::encode_error(ConsoleText{std::string(31, 'x')}), proto::Errc::kOversized);
  EXPECT_EQ(test::decode_error<ConsoleText>({0x0D, 'a'}), proto::Errc::kUnknownType);
}

TEST(LinkQualityMeter, FollowsCflibScoring) {
  LinkQualityMeter meter;
  EXPECT_FALSE(meter.percent());
  meter.record(true, 0);
  EXPECT_DOUBLE_EQ(*meter.percent(), 100.0);
  meter.record(true, 5);
  EXPECT_DOUBLE_EQ(*meter.percent(), 75.0);
  meter.record(false, 3);
  EXPECT_DOUBLE_EQ(*meter.percent(), 50.0) << "a lost packet scores 0";
  meter.record(true, 15);
  EXPECT_DOUBLE_EQ(*meter.percent(), 37.5) << "more than 10 retries scores 0, not a negative number";
}

TEST(LinkQualityMeter, ForgetsPacketsOlderThanTheWindow) {
  LinkQualityMeter meter;
  for (std::size_t i = 0; i < LinkQualityMeter::kWindow; ++i) meter.record(false, 10);
  EXPECT_DOUBLE_EQ(*meter.percent(), 0.0);
  for (std::size_t i = 0; i < LinkQualityMeter::kWindow / 2; ++i) meter.record(true, 0);
  EXPECT_DOUBLE_EQ(*meter.percent(), 50.0);
  for (std::size_t i = 0; i < LinkQualityMeter::kWindow; ++i) meter.record(true, 2);
  EXPECT_DOUBLE_EQ(*meter.percent(), 80.0);
  meter.reset();
  EXPECT_FALSE(meter.percent());
}

}  // namespace
}  // namespace pogo::crtp
