#include "pogo/crtp/quaternion.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "fields.hpp"

namespace pogo::crtp {

namespace {

constexpr std::uint32_t kMagnitudeMax = (1u << 9) - 1;  // 511: nine bits of magnitude, one of sign
// The second-largest component of a unit quaternion is at most 1/sqrt(2), so the three stored ones are
// scaled by sqrt(2) to use the whole 9-bit range.
constexpr double kSmallMax = std::numbers::sqrt2 / 2;

std::array<double, 4> components(const Quaternion& q) { return {q.x, q.y, q.z, q.w}; }

}  // namespace

proto::Status check_unit_quaternion(const Quaternion& q, const char* what) {
  const auto c = components(q);
  for (double v : c) {
    if (!std::isfinite(v)) return proto::make_error(proto::Errc::kNonFinite, std::string(what) + ": non-finite component");
  }
  const double norm = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3]);
  if (std::abs(norm - 1.0) > kQuaternionNormTolerance) {
    return proto::make_error(proto::Errc::kOutOfRange, std::string(what) + ": quaternion norm " + detail::num(norm) +
                                                           " is not within " + detail::num(kQuaternionNormTolerance) +
                                                           " of 1");
  }
  return proto::ok_status();
}

proto::Result<std::uint32_t> compress_quaternion(const Quaternion& q) {
  if (auto unit = check_unit_quaternion(q, "quaternion"); !unit) return unit.error();
  auto c = components(q);
  const double norm = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3]);
  for (double& v : c) v /= norm;

  // First index wins a tie, as in the firmware, so the same input gives the same bits.
  std::uint32_t largest = 0;
  for (std::uint32_t i = 1; i < 4; ++i) {
    if (std::abs(c[i]) > std::abs(c[largest])) largest = i;
  }
  const bool negate = c[largest] < 0;

  std::uint32_t packed = largest;
  for (std::uint32_t i = 0; i < 4; ++i) {
    if (i == largest) continue;
    // Sign rule exactly as quatcompress.h: a zero component gets the sign bit when q is flipped.
    const std::uint32_t sign = (c[i] < 0) != negate ? 1u : 0u;
    const auto magnitude = static_cast<std::uint32_t>(std::floor(kMagnitudeMax * std::abs(c[i]) / kSmallMax + 0.5));
    // Cannot trigger for a normalised input (|c[i]| <= 1/sqrt(2) + rounding); kept so a logic error
    // shows up as an Error rather than as a corrupted neighbouring field.
    if (magnitude > kMagnitudeMax) {
      return proto::make_error(proto::Errc::kOutOfRange, "quaternion component " + detail::num(c[i]) +
                                                             " is larger than the largest one allows");
    }
    packed = (packed << 10) | (sign << 9) | magnitude;
  }
  return packed;
}

proto::Result<Quaternion> decompress_quaternion(std::uint32_t packed) {
  const std::uint32_t largest = packed >> 30;
  std::array<double, 4> c{};
  double sum_squares = 0;
  std::uint32_t bits = packed;
  // The last-stored component sits in the lowest bits, so unpack from index 3 down.
  for (std::uint32_t n = 4; n-- > 0;) {
    if (n == largest) continue;
    const std::uint32_t magnitude = bits & kMagnitudeMax;
    const bool negative = ((bits >> 9) & 1u) != 0;
    bits >>= 10;
    const double v = kSmallMax * magnitude / kMagnitudeMax;
    c[n] = negative ? -v : v;
    sum_squares += v * v;
  }
  if (sum_squares > 1.0) {
    return proto::make_error(proto::Errc::kBadValue, "compressed quaternion " + std::to_string(packed) +
                                                         ": stored components square-sum to " +
                                                         detail::num(sum_squares) + " > 1");
  }
  c[largest] = std::sqrt(1.0 - sum_squares);
  return Quaternion{static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]),
                    static_cast<float>(c[3])};
}

}  // namespace pogo::crtp
