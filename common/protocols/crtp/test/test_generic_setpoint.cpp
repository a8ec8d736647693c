#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "crtp_test_support.hpp"
#include "pogo/crtp/generic_setpoint.hpp"

namespace pogo::crtp {
namespace {

using test::Bytes;

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();

const Quaternion kQ1{0.1f, -0.2f, 0.3f, static_cast<float>(std::sqrt(1.0 - 0.14))};  // packs to 0xC48A44D9

FullStateSetpoint sample_full_state() {
  FullStateSetpoint sp;
  sp.position_m = {1.0f, -2.0f, 0.5f};
  sp.velocity_mps = {0.1f, 0.0f, -0.25f};
  sp.acceleration_mps2 = {0.0f, 0.0f, 9.81f};
  sp.attitude = kQ1;
  sp.rate_radps = {0.1f, -0.2f, 1.0f};
  return sp;
}

// Header (7 << 4) | 0x0C = 0x7C, type 6, then <hhhhhhhhhIhhh: 1000, -2000, 500 mm; 100, 0, -250 mm/s;
// 0, 0, 9810 mm/s^2; quaternion 0xC48A44D9; 100, -200, 1000 mrad/s. 1 + 29 bytes.
const Bytes kFullStateGolden{0x7C, 0x06, 0xE8, 0x03, 0x30, 0xF8, 0xF4, 0x01, 0x64, 0x00, 0x00, 0x00, 0x06, 0xFF, 0x00,
                             0x00, 0x00, 0x00, 0x52, 0x26, 0xD9, 0x44, 0x8A, 0xC4, 0x64, 0x00, 0x38, 0xFF, 0xE8, 0x03};

TEST(FullState, GoldenVector) {
  const Bytes wire = test::wire_of(sample_full_state());
  EXPECT_EQ(wire.size(), 30u) << "the largest setpoint fills the packet exactly";
  EXPECT_EQ(wire, kFullStateGolden);
}

TEST(FullState, RoundTripIsWithinHalfAWireUnitAndStable) {
  FullStateSetpoint sp = sample_full_state();
  sp.position_m = {1.2344f, -0.0006f, 32.767f};
  const auto back = test::round_trip(sp);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(back.position_m[i], sp.position_m[i], 0.5e-3 + 1e-6);
    EXPECT_NEAR(back.velocity_mps[i], sp.velocity_mps[i], 0.5e-3 + 1e-6);
    EXPECT_NEAR(back.acceleration_mps2[i], sp.acceleration_mps2[i], 0.5e-3 + 1e-6);
    EXPECT_NEAR(back.rate_radps[i], sp.rate_radps[i], 0.5e-3 + 1e-6);
  }
  EXPECT_NEAR(back.attitude.w, sp.attitude.w, 2e-3);
  EXPECT_EQ(test::wire_of(back), test::wire_of(sp)) << "a decoded setpoint re-encodes to the same bytes";
}

TEST(FullState, RejectsWhatDoesNotFitInt16) {
  FullStateSetpoint sp = sample_full_state();
  sp.position_m[0] = 32.768f;
  EXPECT_EQ(test::encode_error(sp), proto::Errc::kOutOfRange);
  sp.position_m[0] = -32.768f;  // -32768 mm fits
  EXPECT_EQ(test::round_trip(sp).position_m[0], -32.768f);
  sp.position_m[0] = -32.7695f;
  EXPECT_EQ(test::encode_error(sp), proto::Errc::kOutOfRange);
  sp = sample_full_state();
  sp.velocity_mps[2] = 40.0f;
  EXPECT_EQ(test::encode_error(sp), proto::Errc::kOutOfRange);
  sp = sample_full_state();
  sp.acceleration_mps2[1] = -100.0f;
  EXPECT_EQ(test::encode_error(sp), proto::Errc::kOutOfRange);
  sp = sample_full_state();
  sp.rate_radps[2] = 33.0f;
  EXPECT_EQ(test::encode_error(sp), proto::Errc::kOutOfRange);
  sp = sample_full_state();
  sp.velocity_mps[0] = kNan;
  EXPECT_EQ(test::encode_error(sp), proto::Errc::kNonFinite);
  sp = sample_full_state();
  sp.attitude = {0, 0, 0, 0};
  EXPECT_EQ(test::encode_error(sp), proto::Errc::kOutOfRange);
}

TEST(FullState, DecoderRejectsCorruptPayloads) {
  Bytes wire = kFullStateGolden;
  wire.pop_back();
  EXPECT_EQ(test::decode_error<FullStateSetpoint>(wire), proto::Errc::kTruncated);
  wire = kFullStateGolden;
  wire[1] = 1;  // legacy velocity type, which we do not speak
  EXPECT_EQ(test::decode_error<FullStateSetpoint>(wire), proto::Errc::kUnknownType);
  wire = kFullStateGolden;
  for (int i = 20; i < 24; ++i) wire[i] = 0xFF;  // three stored components at full scale: not a rotation
  EXPECT_EQ(test::decode_error<FullStateSetpoint>(wire), proto::Errc::kBadValue);
  EXPECT_EQ(test::decode_error<FullStateSetpoint>({0x7C}), proto::Errc::kTruncated);
}

TEST(GenericSetpoints, GoldenVectors) {
  EXPECT_EQ(test::wire_of(StopSetpoint{}), (Bytes{0x7C, 0x00}));
  // Type 8, vx 0.5 = 0x3F000000, vy -0.25 = 0xBE800000, vz 0, yaw rate 30 = 0x41F00000.
  EXPECT_EQ(test::wire_of(VelocityWorldSetpoint{0.5f, -0.25f, 0.0f, 30.0f}),
            (Bytes{0x7C, 0x08, 0x00, 0x00, 0x00, 0x3F, 0x00, 0x00, 0x80, 0xBE, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
                   0xF0, 0x41}));
  // Position type 7: 1.0 = 0x3F800000, 2.0, 0.5 = 0x3F000000, yaw 90 = 0x42B40000.
  EXPECT_EQ(test::wire_of(PositionSetpoint{1.0f, 2.0f, 0.5f, 90.0f}),
            (Bytes{0x7C, 0x07, 0x00, 0x00, 0x80, 0x3F, 0x00, 0x00, 0x00, 0x40, 0x00, 0x00, 0x00, 0x3F, 0x00, 0x00,
                   0xB4, 0x42}));
  EXPECT_EQ(test::wire_of(ZDistanceSetpoint{1.0f, 2.0f, 0.5f, 90.0f})[1], 9);
  EXPECT_EQ(test::wire_of(HoverSetpoint{1.0f, 2.0f, 0.5f, 90.0f})[1], 10);
  // Channel 1: header 0x7D, meta command 0, uint32 250.
  EXPECT_EQ(test::wire_of(NotifySetpointStop{250}), (Bytes{0x7D, 0x00, 0xFA, 0x00, 0x00, 0x00}));
}

TEST(GenericSetpoints, RoundTrips) {
  EXPECT_EQ(test::round_trip(StopSetpoint{}), StopSetpoint{});
  const VelocityWorldSetpoint v{0.5f, -0.25f, 1e-3f, -45.0f};
  EXPECT_EQ(test::round_trip(v), v);
  const ZDistanceSetpoint z{-3.0f, 4.5f, 12.0f, 0.8f};
  EXPECT_EQ(test::round_trip(z), z);
  const HoverSetpoint h{0.2f, -0.1f, 5.0f, 0.3f};
  EXPECT_EQ(test::round_trip(h), h);
  const PositionSetpoint p{-1.0f, 2.5f, 0.8f, -170.0f};
  EXPECT_EQ(test::round_trip(p), p);
  const NotifySetpointStop n{0xFFFFFFFFu};
  EXPECT_EQ(test::round_trip(n), n);
}

TEST(GenericSetpoints, EncodersRejectNonFinite) {
  EXPECT_EQ(test::encode_error(VelocityWorldSetpoint{kNan, 0, 0, 0}), proto::Errc::kNonFinite);
  EXPECT_EQ(test::encode_error(ZDistanceSetpoint{0, 0, 0, std::numeric_limits<float>::infinity()}),
            proto::Errc::kNonFinite);
  EXPECT_EQ(test::encode_error(HoverSetpoint{0, 0, kNan, 0}), proto::Errc::kNonFinite);
  EXPECT_EQ(test::encode_error(PositionSetpoint{0, kNan, 0, 0}), proto::Errc::kNonFinite);
}

TEST(GenericSetpoints, DecodersCheckTypeLengthAndChannel) {
  EXPECT_EQ(test::decode_error<StopSetpoint>({0x7C, 0x00, 0x00}), proto::Errc::kOversized);
  EXPECT_EQ(test::decode_error<StopSetpoint>({0x7C}), proto::Errc::kTruncated);
  EXPECT_EQ(test::decode_error<StopSetpoint>({0x7D, 0x00}), proto::Errc::kUnknownType) << "channel 1 is meta";
  EXPECT_EQ(test::decode_error<VelocityWorldSetpoint>({0x7C, 0x08, 0x00}), proto::Errc::kTruncated);
  EXPECT_EQ(test::decode_error<VelocityWorldSetpoint>({0x7C, 0x0A, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}),
            proto::Errc::kUnknownType);
  EXPECT_EQ(test::decode_error<NotifySetpointStop>({0x7D, 0x01, 0, 0, 0, 0}), proto::Errc::kUnknownType);
  EXPECT_EQ(test::decode_error<NotifySetpointStop>({0x7D, 0x00, 0, 0, 0}), proto::Errc::kTruncated);
  // Position yaw field 0x7F800000 = +inf.
  EXPECT_EQ(test::decode_error<PositionSetpoint>(
                {0x7C, 0x07, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0x00, 0x00, 0x80, 0x7F}),
            proto::Errc::kBadValue);
}

}  // namespace
}  // namespace pogo::crtp
