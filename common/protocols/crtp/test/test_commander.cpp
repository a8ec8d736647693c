#include <gtest/gtest.h>

#include <limits>

#include "crtp_test_support.hpp"
#include "pogo/crtp/commander.hpp"

namespace pogo::crtp {
namespace {

using test::Bytes;

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// <fffH after header (3 << 4) | 0x0C | 0: roll 1.5 = 0x3FC00000, pitch field -(-2) = 2.0 = 0x40000000,
// yaw rate 10.0 = 0x41200000, thrust 30000 = 0x7530, all little-endian.
const Bytes kRpytGolden{0x3C, 0x00, 0x00, 0xC0, 0x3F, 0x00, 0x00, 0x00, 0x40,
                        0x00, 0x00, 0x20, 0x41, 0x30, 0x75};

TEST(Rpyt, GoldenVector) {
  const RpytSetpoint sp{1.5f, -2.0f, 10.0f, 30000};
  const Bytes wire = test::wire_of(sp);
  EXPECT_EQ(wire.size(), 15u);
  EXPECT_EQ(wire, kRpytGolden);
  const auto back = decode<RpytSetpoint>(test::packet_of(kRpytGolden));
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(*back, sp) << "the decoder undoes the pitch inversion";
}

TEST(Rpyt, RoundTripsAndRoundsThrustToWholeUnits) {
  const RpytSetpoint sp{-12.25f, 3.5f, -90.0f, 60000};
  EXPECT_EQ(test::round_trip(sp), sp);
  EXPECT_EQ(test::round_trip(RpytSetpoint{0, 0, 0, 1234.4f}).thrust, 1234.0f);
  EXPECT_EQ(test::round_trip(RpytSetpoint{0, 0, 0, 0}).thrust, 0.0f);
}

TEST(Rpyt, EncoderRejectsInsteadOfClamping) {
  EXPECT_EQ(test::encode_error(RpytSetpoint{0, 0, 0, 60000.5f}), proto::Errc::kOutOfRange);
  EXPECT_EQ(test::encode_error(RpytSetpoint{0, 0, 0, 65535}), proto::Errc::kOutOfRange);
  EXPECT_EQ(test::encode_error(RpytSetpoint{0, 0, 0, -1}), proto::Errc::kOutOfRange);
  EXPECT_EQ(test::encode_error(RpytSetpoint{0, 0, 0, kNan}), proto::Errc::kNonFinite);
  EXPECT_EQ(test::encode_error(RpytSetpoint{kNan, 0, 0, 0}), proto::Errc::kNonFinite);
  EXPECT_EQ(test::encode_error(RpytSetpoint{0, -kInf, 0, 0}), proto::Errc::kNonFinite);
  EXPECT_EQ(test::encode_error(RpytSetpoint{0, 0, kInf, 0}), proto::Errc::kNonFinite);
}

TEST(Rpyt, DecoderIsTotal) {
  Bytes short_one = kRpytGolden;
  short_one.pop_back();
  EXPECT_EQ(test::decode_error<RpytSetpoint>(short_one), proto::Errc::kTruncated);
  Bytes long_one = kRpytGolden;
  long_one.push_back(0);
  EXPECT_EQ(test::decode_error<RpytSetpoint>(long_one), proto::Errc::kOversized);
  EXPECT_EQ(test::decode_error<RpytSetpoint>({0x3C}), proto::Errc::kTruncated);
  Bytes other_channel = kRpytGolden;
  other_channel[0] = 0x3D;
  EXPECT_EQ(test::decode_error<RpytSetpoint>(other_channel), proto::Errc::kUnknownType);
  Bytes other_port = kRpytGolden;
  other_port[0] = 0x7C;
  EXPECT_EQ(test::decode_error<RpytSetpoint>(other_port), proto::Errc::kUnknownType);
  Bytes nan_roll = kRpytGolden;
  nan_roll[3] = 0xC0;
  nan_roll[4] = 0x7F;  // 0x7FC00000 is a quiet NaN
  EXPECT_EQ(test::decode_error<RpytSetpoint>(nan_roll), proto::Errc::kBadValue);
  // An oversized payload built by hand, not via parse().
  EXPECT_EQ(decode<RpytSetpoint>(Packet{3, 0, Bytes(40, 0)}).error().code, proto::Errc::kOversized);
}

TEST(Rpyt, DecoderKeepsThrustTheFirmwareWouldCap) {
  Bytes max_thrust = kRpytGolden;
  max_thrust[13] = 0xFF;
  max_thrust[14] = 0xFF;
  const auto sp = decode<RpytSetpoint>(test::packet_of(max_thrust));
  ASSERT_TRUE(sp.ok());
  EXPECT_EQ(sp->thrust, 65535.0f);
}

TEST(ThrustLock, LockedUntilOneZeroThrustSetpoint) {
  ThrustLock lock;
  EXPECT_TRUE(lock.locked());
  EXPECT_EQ(lock.apply(30000), 0) << "a host connecting with the stick up gets nothing";
  EXPECT_EQ(lock.apply(1), 0);
  EXPECT_TRUE(lock.locked());
  EXPECT_EQ(lock.apply(0), 0);
  EXPECT_FALSE(lock.locked());
  EXPECT_EQ(lock.apply(30000), 30000);
  EXPECT_EQ(lock.apply(999), 0) << "below the minimum the firmware commands nothing";
  EXPECT_EQ(lock.apply(1000), 1000);
  EXPECT_EQ(lock.apply(65535), 60000) << "the firmware caps at the maximum";
  EXPECT_EQ(lock.apply(kNan), 0);
  EXPECT_FALSE(lock.locked()) << "low thrust does not re-lock; only the commander does";
}

TEST(ThrustLock, RelocksWhenTheCommanderIsDisabled) {
  ThrustLock lock;
  lock.apply(0);
  EXPECT_EQ(lock.apply(20000), 20000);
  lock.relock();
  EXPECT_EQ(lock.apply(20000), 0);
  EXPECT_EQ(lock.apply(0), 0);
  EXPECT_EQ(lock.apply(20000), 20000);
}

TEST(ThrustLock, DrivenByDecodedPackets) {
  ThrustLock lock;
  const auto hover = decode<RpytSetpoint>(test::packet_of(kRpytGolden));
  ASSERT_TRUE(hover.ok());
  EXPECT_EQ(lock.apply(hover->thrust), 0);
  const auto zero = decode<RpytSetpoint>(*encode(RpytSetpoint{}));
  ASSERT_TRUE(zero.ok());
  lock.apply(zero->thrust);
  EXPECT_EQ(lock.apply(hover->thrust), 30000);
}

}  // namespace
}  // namespace pogo::crtp
