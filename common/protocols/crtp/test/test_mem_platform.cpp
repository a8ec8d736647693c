#include <gtest/gtest.h>

#include "crtp_test_support.hpp"
#include "pogo/crtp/config_block.hpp"
#include "pogo/crtp/mem.hpp"
#include "pogo/crtp/platform.hpp"

namespace pogo::crtp {
namespace {

using test::Bytes;

// Memory subsystem: header (4 << 4) | 0x0C | channel = 0x4C info, 0x4D read, 0x4E write (crtp_mem.c, cflib mem/).
TEST(Mem, RequestGoldenVectors) {
  EXPECT_EQ(test::wire_of(MemCountRequest{}), (Bytes{0x4C, 0x01}));
  EXPECT_EQ(test::wire_of(MemDetailsRequest{3}), (Bytes{0x4C, 0x02, 0x03}));
  EXPECT_EQ(test::wire_of(MemReadRequest{0, 0x10, 5}), (Bytes{0x4D, 0x00, 0x10, 0x00, 0x00, 0x00, 0x05}));
  EXPECT_EQ(test::wire_of(MemWriteRequest{2, 0x01020304, {0xAA, 0xBB}}), (Bytes{0x4E, 0x02, 0x04, 0x03, 0x02, 0x01, 0xAA, 0xBB}));
  EXPECT_EQ(test::encode_error(MemReadRequest{0, 0, 25}), proto::Errc::kOutOfRange) << "a reply holds 24 bytes";
  EXPECT_EQ(test::encode_error(MemWriteRequest{0, 0, Bytes(26, 0)}), proto::Errc::kBadValue);
  EXPECT_EQ(test::encode_error(MemWriteRequest{0, 0, {}}), proto::Errc::kBadValue);
}

TEST(Mem, RepliesAsTheFirmwareSendsThem) {
  // [2, id, type, u32 size, 8-byte serial]: the EEPROM of a bare Crazyflie 2.1, 8191 bytes.
  Bytes eeprom{0x4C, 0x02, 0x00, 0x00, 0xFF, 0x1F, 0x00, 0x00};
  eeprom.insert(eeprom.end(), 8, 0x00);
  EXPECT_EQ(test::wire_of(MemDetailsReply{0, MemDetails{mem_type::kEeprom, 8191, Bytes(8, 0)}}), eeprom);
  EXPECT_EQ(test::wire_of(MemDetailsReply{7, std::nullopt}), (Bytes{0x4C, 0x02, 0x07})) << "no memory 7: the id alone";
  const auto missing = decode<MemDetailsReply>(test::packet_of({0x4C, 0x02, 0x07}));
  ASSERT_TRUE(missing.ok());
  EXPECT_FALSE(missing->details.has_value());
  // The firmware of December 2025 on sends 12 serial bytes.
  Bytes twelve{0x4C, 0x02, 0x04, 0x20, 0x00, 0x80, 0x01, 0x00};
  twelve.insert(twelve.end(), 12, 0x01);
  const auto longer = decode<MemDetailsReply>(test::packet_of(twelve));
  ASSERT_TRUE(longer.ok()) << longer.error().message;
  EXPECT_EQ(longer->details->size, 0x18000u);
  EXPECT_EQ(longer->details->serial.size(), 12u);
  EXPECT_EQ(test::decode_error<MemDetailsReply>({0x4C, 0x02, 0x00, 0x00, 0xFF, 0x1F, 0x00, 0x00, 0x01}), proto::Errc::kBadValue);
  EXPECT_EQ(test::wire_of(MemCountReply{4}), (Bytes{0x4C, 0x01, 0x04}));
  EXPECT_EQ(test::wire_of(MemReadReply{0, 16, 0, {0xE7, 0xE7}}), (Bytes{0x4D, 0x00, 0x10, 0, 0, 0, 0x00, 0xE7, 0xE7}));
  EXPECT_EQ(test::wire_of(MemReadReply{0, 8190, kMemStatusIo, {}}), (Bytes{0x4D, 0x00, 0xFE, 0x1F, 0, 0, 0x05}));
  EXPECT_EQ(test::decode_error<MemReadReply>({0x4D, 0x00, 0xFE, 0x1F, 0, 0, 0x05, 0x01}), proto::Errc::kBadValue)
      << "a refused read carries no data";
  EXPECT_EQ(test::wire_of(MemWriteReply{0, 0, 0}), (Bytes{0x4E, 0x00, 0, 0, 0, 0, 0x00}));
  EXPECT_EQ(test::decode_error<MemWriteReply>({0x4E, 0x00, 0, 0, 0}), proto::Errc::kTruncated);
}

TEST(ConfigBlock, TheDumpOfARealCrazyflieDecodes) {
  // Published by the cfcli tool's documentation: channel 60, 2M, no trims, E7E7E7E7E7; the checksum is the byte sum.
  Bytes dump{0x30, 0x78, 0x42, 0x43, 0x01, 0x3C, 0x02};
  dump.insert(dump.end(), 8, 0x00);
  dump.insert(dump.end(), {0xE7, 0xE7, 0xE7, 0xE7, 0xE7, 0xEF});
  const auto b = decode_config_block(dump);
  ASSERT_TRUE(b.ok()) << b.error().message;
  EXPECT_EQ(b->version, 1);
  EXPECT_EQ(b->radio_channel, 60);
  EXPECT_EQ(b->radio_data_rate, 2);
  EXPECT_EQ(b->radio_address, 0xE7E7E7E7E7u);
  EXPECT_EQ(encode_config_block(*b).value(), dump);
}

TEST(ConfigBlock, DamagedOrForeignBlocksAreRefused) {
  const auto good = encode_config_block(ConfigBlock{1, 80, 2, 0.5f, -0.25f, 0xE7E7E7E701}).value();
  ASSERT_EQ(good.size(), kConfigBlockV1Bytes);
  EXPECT_EQ(decode_config_block(good).value().radio_address, 0xE7E7E7E701u);
  for (std::size_t i = 0; i < good.size(); ++i) {
    Bytes bad = good;
    bad[i] ^= 0x01;
    EXPECT_FALSE(decode_config_block(bad).ok()) << "a flipped bit in byte " << i << " went unnoticed";
  }
  EXPECT_EQ(decode_config_block(Bytes(8191, 0xFF)).error().code, proto::Errc::kBadValue) << "an erased EEPROM";
  EXPECT_EQ(decode_config_block(Bytes(good.begin(), good.begin() + 18)).error().code, proto::Errc::kTruncated);
  const auto v0 = encode_config_block(ConfigBlock{0, 10, 0, 0.0f, 0.0f, 0xE7E7E7E7E7}).value();
  EXPECT_EQ(v0.size(), kConfigBlockV0Bytes);
  EXPECT_EQ(decode_config_block(v0).value().radio_channel, 10);
  EXPECT_EQ(encode_config_block(ConfigBlock{1, 126, 2, 0, 0, 0}).error().code, proto::Errc::kOutOfRange);
  EXPECT_EQ(encode_config_block(ConfigBlock{1, 80, 3, 0, 0, 0}).error().code, proto::Errc::kOutOfRange);
  EXPECT_EQ(encode_config_block(ConfigBlock{2, 80, 2, 0, 0, 0}).error().code, proto::Errc::kBadVersion);
  EXPECT_EQ(encode_config_block(ConfigBlock{1, 80, 2, 0, 0, std::uint64_t{1} << 40}).error().code, proto::Errc::kOutOfRange);
}

// Port 13 channel 0 (0xDC): the platform commands cflib sends to firmware before protocol 12.
TEST(Platform, CommandsAndTheirReplies) {
  EXPECT_EQ(test::wire_of(PlatformArmRequest{true}), (Bytes{0xDC, 0x01, 0x01}));
  EXPECT_EQ(test::wire_of(PlatformArmRequest{false}), (Bytes{0xDC, 0x01, 0x00}));
  EXPECT_EQ(test::wire_of(PlatformRecoverRequest{}), (Bytes{0xDC, 0x02}));
  EXPECT_EQ(test::wire_of(PlatformUserNotification{false}), (Bytes{0xDC, 0x03, 0x00}));
  EXPECT_TRUE(decode<PlatformArmRequest>(test::packet_of({0xDC, 0x01, 0x07})).value().arm) << "any non-zero byte arms";
  EXPECT_EQ(test::wire_of(PlatformArmReply{true, std::nullopt}), (Bytes{0xDC, 0x01, 0x01})) << "the firmware's 2-byte reply";
  const auto three = decode<PlatformArmReply>(test::packet_of({0xDC, 0x01, 0x01, 0x00}));
  ASSERT_TRUE(three.ok());
  EXPECT_EQ(three->is_armed, std::optional<bool>(false));
  EXPECT_EQ(test::wire_of(PlatformEmptyReply{}), (Bytes{0xDC}));
  EXPECT_EQ(test::decode_error<PlatformArmReply>({0xDC, 0x01}), proto::Errc::kTruncated);
}

TEST(Platform, TheLinkSourceIsPaddedToThirtyBytes) {
  const Bytes wire = test::wire_of(LinkSourceReply{});
  ASSERT_EQ(wire.size(), 1 + kLinkSourceBytes);
  EXPECT_EQ(wire[0], 0xFD);
  EXPECT_EQ(std::string(wire.begin() + 1, wire.begin() + 19), "Bitcraze Crazyflie");
  EXPECT_EQ(wire.back(), 0x00);
  EXPECT_EQ(test::round_trip(LinkSourceReply{}).text, "Bitcraze Crazyflie");
  EXPECT_EQ(test::encode_error(LinkSourceReply{std::string(31, 'x')}), proto::Errc::kBadValue);
}

}  // namespace
}  // namespace pogo::crtp
