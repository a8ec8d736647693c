// The log and param value types: fp16 against IEEE binary16 and every type's range checks.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "pogo/crtp/param.hpp"
#include "pogo/crtp/var_types.hpp"

namespace pogo::crtp {
namespace {

TEST(Fp16, KnownValuesBothWays) {
  // IEEE 754 binary16: 1.0 = 0x3C00, -2.0 = 0xC000, 65504 = 0x7BFF (largest), 2^-14 = 0x0400 (smallest normal),
  // 2^-24 = 0x0001 (smallest subnormal), 0.333251953125 = 0x3555, infinity 0x7C00.
  EXPECT_EQ(float_to_half(1.0f), 0x3C00);
  EXPECT_EQ(float_to_half(-2.0f), 0xC000);
  EXPECT_EQ(float_to_half(65504.0f), 0x7BFF);
  EXPECT_EQ(float_to_half(std::ldexp(1.0f, -14)), 0x0400);
  EXPECT_EQ(float_to_half(std::ldexp(1.0f, -24)), 0x0001);
  EXPECT_EQ(float_to_half(1.0f / 3.0f), 0x3555);
  EXPECT_EQ(float_to_half(std::numeric_limits<float>::infinity()), 0x7C00);
  EXPECT_EQ(float_to_half(70000.0f), 0x7C00) << "beyond the largest half";
  EXPECT_EQ(float_to_half(-0.0f), 0x8000);
  EXPECT_EQ(half_to_float(0x3C00), 1.0f);
  EXPECT_EQ(half_to_float(0x7BFF), 65504.0f);
  EXPECT_EQ(half_to_float(0x0001), std::ldexp(1.0f, -24));
  EXPECT_EQ(half_to_float(0x3555), 0.333251953125f);
  EXPECT_TRUE(std::isinf(half_to_float(0xFC00)) && half_to_float(0xFC00) < 0.0f);
  EXPECT_TRUE(std::isnan(half_to_float(0x7E00)));
  EXPECT_TRUE(std::isnan(half_to_float(float_to_half(std::numeric_limits<float>::quiet_NaN()))));
}

TEST(Fp16, RoundsToNearestEven) {
  // 1 + 2^-11 lies halfway between 1 (0x3C00) and 1 + 2^-10 (0x3C01): even wins. 1 + 3 * 2^-11: halfway, up to 0x3C02.
  EXPECT_EQ(float_to_half(1.0f + std::ldexp(1.0f, -11)), 0x3C00);
  EXPECT_EQ(float_to_half(1.0f + 3.0f * std::ldexp(1.0f, -11)), 0x3C02);
  EXPECT_EQ(float_to_half(1.0f + std::ldexp(1.0f, -11) + std::ldexp(1.0f, -20)), 0x3C01) << "above halfway";
  EXPECT_EQ(float_to_half(65519.0f), 0x7BFF) << "just below the rounding edge to infinity";
  EXPECT_EQ(float_to_half(65520.0f), 0x7C00);
}

TEST(Fp16, EveryHalfSurvivesTheRoundTrip) {
  for (std::uint32_t h = 0; h <= 0xFFFF; ++h) {
    const float f = half_to_float(static_cast<std::uint16_t>(h));
    if (std::isnan(f)) continue;
    ASSERT_EQ(float_to_half(f), h) << h;
  }
}

TEST(VarTypes, EncodeChecksRangesAndDecodeIsExact) {
  EXPECT_EQ(*encode_var(VarType::kUint16, 65535, "x"), (std::vector<std::uint8_t>{0xFF, 0xFF}));
  EXPECT_EQ(encode_var(VarType::kUint16, 65536, "x").error().code, proto::Errc::kOutOfRange);
  EXPECT_EQ(encode_var(VarType::kInt8, -129, "x").error().code, proto::Errc::kOutOfRange);
  EXPECT_EQ(encode_var(VarType::kUint8, 1.5, "x").error().code, proto::Errc::kOutOfRange) << "not whole";
  EXPECT_EQ(encode_var(VarType::kFloat, NAN, "pm.vbat").error().code, proto::Errc::kNonFinite);
  EXPECT_NE(encode_var(VarType::kFloat, NAN, "pm.vbat").error().message.find("pm.vbat"), std::string::npos);
  EXPECT_EQ(encode_var(VarType::kFp16, 1e5, "x").error().code, proto::Errc::kOutOfRange);
  EXPECT_EQ(*encode_var(VarType::kInt32, -2, "x"), (std::vector<std::uint8_t>{0xFE, 0xFF, 0xFF, 0xFF}));
  EXPECT_EQ(*decode_var(VarType::kInt16, std::vector<std::uint8_t>{0x00, 0x80}), -32768.0);
  EXPECT_EQ(*decode_var(VarType::kFloat, *encode_var(VarType::kFloat, 3.7f, "x")), static_cast<double>(3.7f));
  EXPECT_EQ(*decode_var(VarType::kFp16, std::vector<std::uint8_t>{0x00, 0x3C}), 1.0);
  EXPECT_EQ(decode_var(VarType::kUint32, std::vector<std::uint8_t>{1, 2}).error().code, proto::Errc::kTruncated);
  EXPECT_FALSE(log_var_type(0));
  EXPECT_FALSE(log_var_type(9)) << "64-bit types are params only";
  EXPECT_EQ(*log_var_type(8), VarType::kFp16);
}

TEST(VarTypes, FetchedAsTruncatesAndSaturatesWhereTheCastWouldWrap) {
  EXPECT_EQ(fetched_as(VarType::kUint8, 300.0), 255.0);
  EXPECT_EQ(fetched_as(VarType::kUint8, -1.0), 0.0);
  EXPECT_EQ(fetched_as(VarType::kInt8, -3.7), -3.0) << "toward zero";
  EXPECT_EQ(fetched_as(VarType::kUint16, 30000.9), 30000.0);
  EXPECT_EQ(fetched_as(VarType::kInt32, 1e12), 2147483647.0);
  EXPECT_EQ(fetched_as(VarType::kUint32, NAN), 0.0);
  EXPECT_EQ(fetched_as(VarType::kFp16, 1e6), 65504.0);
  EXPECT_EQ(fetched_as(VarType::kFloat, 3.25), 3.25);
  for (double v : {300.0, -3.7, 1e12, 70000.0}) {
    for (VarType t : {VarType::kUint8, VarType::kInt8, VarType::kUint16, VarType::kInt16, VarType::kUint32, VarType::kInt32,
                      VarType::kFp16, VarType::kFloat}) {
      EXPECT_TRUE(encode_var(t, fetched_as(t, v), "x").ok()) << var_type_name(t) << " " << v;
    }
  }
}

TEST(VarTypes, ParamTypeBytes) {
  EXPECT_EQ(*param_var_type(0x08), VarType::kUint8);
  EXPECT_EQ(*param_var_type(0x06), VarType::kFloat);
  EXPECT_EQ(*param_var_type(0x06 | param_type::kReadOnly | param_type::kCore), VarType::kFloat) << "flags do not change the kind";
  EXPECT_EQ(*param_var_type(0x05), VarType::kFp16);
  EXPECT_FALSE(param_var_type(0x04)) << "a 1-byte float does not exist";
  EXPECT_FALSE(param_var_type(0x0C));
  for (VarType t : {VarType::kUint8, VarType::kUint16, VarType::kUint32, VarType::kUint64, VarType::kInt8, VarType::kInt16,
                    VarType::kInt32, VarType::kInt64, VarType::kFp16, VarType::kFloat, VarType::kDouble}) {
    EXPECT_EQ(*param_var_type(param_kind(t)), t);
    EXPECT_EQ(std::size_t{1} << (param_kind(t) & param_type::kSizeMask), var_size(t));
  }
}

}  // namespace
}  // namespace pogo::crtp

namespace pogo::crtp {
namespace {

TEST(VarTypes, NamesRoundTrip) {
  for (std::uint8_t code = 1; code <= 11; ++code) {
    const auto t = static_cast<VarType>(code);
    EXPECT_EQ(var_type_of_name(var_type_name(t)), std::optional<VarType>(t)) << var_type_name(t);
  }
  EXPECT_FALSE(var_type_of_name("uint8").has_value());
  EXPECT_FALSE(var_type_of_name("").has_value());
}

}  // namespace
}  // namespace pogo::crtp
