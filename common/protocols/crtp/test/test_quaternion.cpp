#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "pogo/crtp/quaternion.hpp"

namespace pogo::crtp {
namespace {

// Expected words written from the documented layout, not from the implementation:
// index of the largest in bits 31..30, then per other component sign << 9 | round(511 sqrt(2) |q_i|).
TEST(Quaternion, GoldenWords) {
  EXPECT_EQ(*compress_quaternion({0, 0, 0, 1}), 0xC0000000u) << "w largest, the rest zero";
  // x: round(72.27) = 72; y: sign, round(144.53) = 145 -> 0x291; z: round(216.80) = 217.
  const Quaternion q{0.1f, -0.2f, 0.3f, static_cast<float>(std::sqrt(1.0 - 0.14))};
  EXPECT_EQ(*compress_quaternion(q), (3u << 30) | (72u << 20) | (0x291u << 10) | 217u);
  EXPECT_EQ(*compress_quaternion(q), 0xC48A44D9u);
  // A four-way tie goes to index 0, like quatcompress.h; 0.5 -> round(361.33) = 361 each.
  EXPECT_EQ(*compress_quaternion({0.5f, 0.5f, 0.5f, 0.5f}), (361u << 20) | (361u << 10) | 361u);
  // Flipping q to make w positive gives the zero components the sign bit, as the firmware does.
  EXPECT_EQ(*compress_quaternion({0, 0, 0, -1}), 0xE0080200u);
}

TEST(Quaternion, GoldenDecode) {
  EXPECT_EQ(*decompress_quaternion(0xC0000000u), (Quaternion{0, 0, 0, 1}));
  const auto q = *decompress_quaternion(0xC48A44D9u);
  EXPECT_NEAR(q.x, 72 / (511 * std::sqrt(2.0)), 1e-7);
  EXPECT_NEAR(q.y, -145 / (511 * std::sqrt(2.0)), 1e-7);
  EXPECT_NEAR(q.z, 217 / (511 * std::sqrt(2.0)), 1e-7);
  EXPECT_NEAR(q.w, std::sqrt(1.0 - q.x * q.x - q.y * q.y - q.z * q.z), 1e-7);
}

TEST(Quaternion, NegatedQuaternionIsTheSameRotation) {
  const Quaternion q{0.3f, -0.1f, 0.2f, -0.927f};
  const Quaternion minus{-q.x, -q.y, -q.z, -q.w};
  auto a = *decompress_quaternion(*compress_quaternion(q));
  auto b = *decompress_quaternion(*compress_quaternion(minus));
  EXPECT_NEAR(a.x, b.x, 1e-7);
  EXPECT_NEAR(a.w, b.w, 1e-7);
  EXPECT_GT(a.w, 0) << "the largest component comes back positive";
}

TEST(Quaternion, RoundTripErrorBoundOverRandomUnitQuaternions) {
  std::mt19937_64 rng(20240611);
  std::normal_distribution<double> normal;
  double worst_component = 0;
  double worst_angle_rad = 0;
  for (int n = 0; n < 100000; ++n) {
    double c[4];
    double norm = 0;
    for (double& v : c) {
      v = normal(rng);
      norm += v * v;
    }
    norm = std::sqrt(norm);
    const Quaternion q{static_cast<float>(c[0] / norm), static_cast<float>(c[1] / norm), static_cast<float>(c[2] / norm),
                       static_cast<float>(c[3] / norm)};
    const auto packed = compress_quaternion(q);
    ASSERT_TRUE(packed.ok()) << packed.error().message;
    const auto back = decompress_quaternion(*packed);
    ASSERT_TRUE(back.ok()) << back.error().message;
    const double dot = q.x * back->x + q.y * back->y + q.z * back->z + q.w * back->w;
    const double s = dot < 0 ? -1 : 1;  // q and -q are one rotation
    worst_component = std::max({worst_component, std::abs(q.x - s * back->x), std::abs(q.y - s * back->y),
                                std::abs(q.z - s * back->z), std::abs(q.w - s * back->w)});
    worst_angle_rad = std::max(worst_angle_rad, 2 * std::acos(std::min(1.0, std::abs(dot))));
  }
  EXPECT_LT(worst_component, 2e-3);
  EXPECT_LT(worst_angle_rad, 5e-3);
  RecordProperty("worst_component_error", std::to_string(worst_component));
  RecordProperty("worst_angle_error_rad", std::to_string(worst_angle_rad));
}

TEST(Quaternion, EncoderRejectsWhatIsNotARotation) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_EQ(compress_quaternion({nan, 0, 0, 1}).error().code, proto::Errc::kNonFinite);
  EXPECT_EQ(compress_quaternion({0, inf, 0, 1}).error().code, proto::Errc::kNonFinite);
  EXPECT_EQ(compress_quaternion({0, 0, 0, 0}).error().code, proto::Errc::kOutOfRange);
  EXPECT_EQ(compress_quaternion({0, 0, 0, 1.1f}).error().code, proto::Errc::kOutOfRange);
  EXPECT_EQ(compress_quaternion({0, 0, 0, 0.98f}).error().code, proto::Errc::kOutOfRange);
  // Slightly off unit norm is renormalised, not rejected.
  EXPECT_EQ(*compress_quaternion({0, 0, 0.6f * 1.005f, 0.8f * 1.005f}), *compress_quaternion({0, 0, 0.6f, 0.8f}));
}

TEST(Quaternion, DecoderRejectsImpossibleWordsAndIsTotal) {
  // All three stored components at 1/sqrt(2): squares sum to 1.5.
  EXPECT_EQ(decompress_quaternion(0xC0000000u | (511u << 20) | (511u << 10) | 511u).error().code,
            proto::Errc::kBadValue);
  std::mt19937 rng(7);
  int accepted = 0;
  for (int n = 0; n < 200000; ++n) {
    const auto q = decompress_quaternion(static_cast<std::uint32_t>(rng()));
    if (!q.ok()) continue;
    ++accepted;
    const double norm = std::sqrt(q->x * q->x + q->y * q->y + q->z * q->z + q->w * q->w);
    ASSERT_TRUE(std::isfinite(norm));
    ASSERT_NEAR(norm, 1.0, 1e-6);
  }
  EXPECT_GT(accepted, 0);
}

}  // namespace
}  // namespace pogo::crtp
