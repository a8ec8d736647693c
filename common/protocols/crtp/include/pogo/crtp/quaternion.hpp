#pragma once
// The firmware's 32-bit "smallest three" quaternion compression (quatcompress.h), used by full-state
// setpoints and packed poses.
//
// Layout: bits 31..30 hold the index of the largest-magnitude component of [x, y, z, w]; the other three
// follow in index order, 10 bits each from bit 29 down: sign << 9 | round(511 * |q_i| * sqrt(2)), the
// signs taken after flipping q so that the largest component is positive (q and -q are the same
// rotation). The receiver rebuilds the largest component from the unit norm. Resolution is
// 1/(511 sqrt 2) ~ 1.4e-3 per component.

#include <cstdint>

#include "pogo/protocols/result.hpp"

namespace pogo::crtp {

/// A rotation as [x, y, z, w], the order the firmware and cflib use.
struct Quaternion {
  float x = 0;
  float y = 0;
  float z = 0;
  float w = 1;
  bool operator==(const Quaternion&) const = default;
};

/// How far from unit norm an encoded quaternion may be. Inside it the input is renormalised (float
/// mocap quaternions drift by ~1e-7); outside it the caller has a bug, and guessing would hide it.
inline constexpr double kQuaternionNormTolerance = 1e-2;

/// Fails on non-finite components or a norm outside 1 +- kQuaternionNormTolerance.
proto::Result<std::uint32_t> compress_quaternion(const Quaternion& q);

/// Total: fails when the three stored components square-sum above 1 (no valid encoding does; the
/// firmware would compute sqrt of a negative number there).
proto::Result<Quaternion> decompress_quaternion(std::uint32_t packed);

/// Shared by the encoders that carry quaternions as four floats: finite and within the tolerance.
proto::Status check_unit_quaternion(const Quaternion& q, const char* what);

}  // namespace pogo::crtp
