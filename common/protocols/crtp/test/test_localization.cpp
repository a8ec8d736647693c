#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "crtp_test_support.hpp"
#include "pogo/crtp/localization.hpp"

namespace pogo::crtp {
namespace {

using test::Bytes;

const Quaternion kQ1{0.1f, -0.2f, 0.3f, static_cast<float>(std::sqrt(1.0 - 0.14))};  // packs to 0xC48A44D9

TEST(ExternalPosition, GoldenVectorAndRoundTrip) {
  // Header (6 << 4) | 0x0C | 0; 0.25 = 0x3E800000, -1.5 = 0xBFC00000, 0.75 = 0x3F400000.
  const ExternalPosition p{{0.25f, -1.5f, 0.75f}};
  EXPECT_EQ(test::wire_of(p), (Bytes{0x6C, 0x00, 0x00, 0x80, 0x3E, 0x00, 0x00, 0xC0, 0xBF, 0x00, 0x00, 0x40, 0x3F}));
  EXPECT_EQ(test::round_trip(p), p);
  EXPECT_EQ(test::encode_error(ExternalPosition{{0, std::numeric_limits<float>::quiet_NaN(), 0}}),
            proto::Errc::kNonFinite);
  EXPECT_EQ(test::decode_error<ExternalPosition>({0x6C, 0, 0, 0, 0}), proto::Errc::kTruncated);
}

// Header 0x6D (channel 1), type 8, then x 1.0, y 2.0, z -0.5 (0xBF000000), qx 0, qy 0, qz 0.6 (0x3F19999A),
// qw 0.8 (0x3F4CCCCD).
const Bytes kExtPoseGolden{0x6D, 0x08, 0x00, 0x00, 0x80, 0x3F, 0x00, 0x00, 0x00, 0x40, 0x00, 0x00, 0x00, 0xBF, 0x00,
                           0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x9A, 0x99, 0x19, 0x3F, 0xCD, 0xCC, 0x4C, 0x3F};

TEST(ExternalPose, GoldenVectorAndRoundTrip) {
  const ExternalPose pose{{1.0f, 2.0f, -0.5f}, {0.0f, 0.0f, 0.6f, 0.8f}};
  EXPECT_EQ(test::wire_of(pose), kExtPoseGolden);
  EXPECT_EQ(test::round_trip(pose), pose);
}

TEST(ExternalPose, QuaternionMustBeARotationBothWays) {
  EXPECT_EQ(test::encode_error(ExternalPose{{0, 0, 0}, {0, 0, 0, 0}}), proto::Errc::kOutOfRange);
  EXPECT_EQ(test::encode_error(ExternalPose{{0, 0, 0}, {0, 0, 0, 2}}), proto::Errc::kOutOfRange);
  EXPECT_EQ(test::encode_error(ExternalPose{{0, 0, 0}, {std::numeric_limits<float>::quiet_NaN(), 0, 0, 1}}),
            proto::Errc::kNonFinite);
  Bytes zero_quat = kExtPoseGolden;
  for (std::size_t i = 18; i < 30; ++i) zero_quat[i] = 0;
  EXPECT_EQ(test::decode_error<ExternalPose>(zero_quat), proto::Errc::kBadValue);
  Bytes wrong_type = kExtPoseGolden;
  wrong_type[1] = 9;
  EXPECT_EQ(test::decode_error<ExternalPose>(wrong_type), proto::Errc::kUnknownType);
  Bytes short_one = kExtPoseGolden;
  short_one.resize(29);
  EXPECT_EQ(test::decode_error<ExternalPose>(short_one), proto::Errc::kTruncated);
}

// Header 0x6D, type 9, then 11-byte items {id; int16 x, y, z mm; uint32 quaternion}:
// id 7 at (1234, -500, 2000) mm with 0xC48A44D9; id 0xE7 at (0, 0, 300) mm with identity 0xC0000000.
const Bytes kPackedPoseGolden{0x6D, 0x09, 0x07, 0xD2, 0x04, 0x0C, 0xFE, 0xD0, 0x07, 0xD9, 0x44, 0x8A,
                              0xC4, 0xE7, 0x00, 0x00, 0x00, 0x00, 0x2C, 0x01, 0x00, 0x00, 0x00, 0xC0};

PackedPose sample_packed_pose() {
  return PackedPose{{{7, {1.234f, -0.5f, 2.0f}, kQ1}, {0xE7, {0.0f, 0.0f, 0.3f}, {0, 0, 0, 1}}}};
}

TEST(PackedPose, GoldenVectorAndRoundTrip) {
  EXPECT_EQ(test::wire_of(sample_packed_pose()), kPackedPoseGolden);
  const auto back = test::round_trip(sample_packed_pose());
  ASSERT_EQ(back.items.size(), 2u);
  EXPECT_EQ(back.items[0].id, 7);
  EXPECT_NEAR(back.items[0].position_m[0], 1.234f, 1e-6);
  EXPECT_NEAR(back.items[0].attitude.y, -0.2f, 2e-3);
  EXPECT_EQ(back.items[1].id, 0xE7);
  EXPECT_EQ(back.items[1].attitude, (Quaternion{0, 0, 0, 1}));
  EXPECT_EQ(test::wire_of(back), kPackedPoseGolden);
}

TEST(PackedPose, ItemCountRespectsThePayloadLimit) {
  static_assert(1 + kMaxPackedPoseItems * kPackedPoseItemBytes <= kMaxPayload);
  static_assert(1 + (kMaxPackedPoseItems + 1) * kPackedPoseItemBytes > kMaxPayload);
  PackedPose three = sample_packed_pose();
  three.items.push_back(three.items[0]);
  EXPECT_EQ(test::encode_error(three), proto::Errc::kOversized);
  EXPECT_EQ(test::encode_error(PackedPose{}), proto::Errc::kBadValue);
  PackedPose one = sample_packed_pose();
  one.items.pop_back();
  EXPECT_EQ(test::round_trip(one).items.size(), 1u);
}

TEST(PackedPose, RejectsOutOfRangeItems) {
  PackedPose far = sample_packed_pose();
  far.items[1].position_m[2] = 40.0f;
  EXPECT_EQ(test::encode_error(far), proto::Errc::kOutOfRange);
  PackedPose bad_quat = sample_packed_pose();
  bad_quat.items[0].attitude = {1, 1, 0, 0};
  EXPECT_EQ(test::encode_error(bad_quat), proto::Errc::kOutOfRange);
}

TEST(PackedPose, DecoderNeedsWholeItems) {
  Bytes partial = kPackedPoseGolden;
  partial.pop_back();
  EXPECT_EQ(test::decode_error<PackedPose>(partial), proto::Errc::kBadValue);
  EXPECT_EQ(test::decode_error<PackedPose>({0x6D, 0x09}), proto::Errc::kBadValue) << "no items at all";
  Bytes bad_quat = kPackedPoseGolden;
  bad_quat[9] = bad_quat[10] = bad_quat[11] = 0xFF;
  bad_quat[12] = 0xFF;
  EXPECT_EQ(test::decode_error<PackedPose>(bad_quat), proto::Errc::kBadValue);
}

TEST(PackedPosition, GoldenVectorLimitAndRoundTrip) {
  // Header 0x6E (channel 2), no type byte, four 7-byte items {id; int16 x, y, z mm} fill 28 of 30 bytes.
  PackedPosition p;
  for (std::uint8_t i = 1; i <= 4; ++i) {
    p.items.push_back({i, {i * 0.1f, -(i * 0.1f), 1.0f + i * 0.001f}});
  }
  EXPECT_EQ(test::wire_of(p), (Bytes{0x6E, 0x01, 0x64, 0x00, 0x9C, 0xFF, 0xE9, 0x03, 0x02, 0xC8, 0x00, 0x38, 0xFF, 0xEA,
                                     0x03, 0x03, 0x2C, 0x01, 0xD4, 0xFE, 0xEB, 0x03, 0x04, 0x90, 0x01, 0x70, 0xFE, 0xEC,
                                     0x03}));
  const auto back = test::round_trip(p);
  ASSERT_EQ(back.items.size(), 4u);
  EXPECT_NEAR(back.items[3].position_m[2], 1.004f, 1e-6);
  static_assert(kMaxPackedPositionItems * kPackedPositionItemBytes <= kMaxPayload);
  static_assert((kMaxPackedPositionItems + 1) * kPackedPositionItemBytes > kMaxPayload);
  p.items.push_back(p.items[0]);
  EXPECT_EQ(test::encode_error(p), proto::Errc::kOversized);
  EXPECT_EQ(test::encode_error(PackedPosition{}), proto::Errc::kBadValue);
  EXPECT_EQ(test::decode_error<PackedPosition>({0x6E, 1, 2, 3}), proto::Errc::kBadValue);
  EXPECT_EQ(test::decode_error<PackedPosition>({0x6E}), proto::Errc::kBadValue);
}

TEST(LocalizationEmergencyStop, GoldenVectors) {
  EXPECT_EQ(test::wire_of(LocalizationEmergencyStop{}), (Bytes{0x6D, 0x03}));
  EXPECT_EQ(test::wire_of(LocalizationEmergencyStopWatchdog{}), (Bytes{0x6D, 0x04}));
  EXPECT_EQ(test::decode_error<LocalizationEmergencyStop>({0x6D, 0x03, 0x00}), proto::Errc::kOversized);
}

}  // namespace
}  // namespace pogo::crtp
