#pragma once
// Motive streams Y-up by default; the Crazyflie world is Z-up. Y-up -> Z-up is a +90 degree rotation
// about x: position (x, y, z) -> (x, -z, y) and the quaternion's vector part the same way,
// (qx, qy, qz, qw) -> (qx, -qz, qy, qw). kZUpToYUp is its inverse, for a server that emulates Motive.

#include <array>

#include "pogo/natnet/frame.hpp"
#include "pogo/natnet/geometry.hpp"

namespace pogo::natnet {

enum class AxisConversion { kNone, kYUpToZUp, kZUpToYUp };

/// The components (x, y, z) of a position, or of a quaternion's vector part, converted; any scalar (VRPN's doubles too).
template <class T>
std::array<T, 3> convert_xyz(T x, T y, T z, AxisConversion c) {
  switch (c) {
    case AxisConversion::kNone: return {x, y, z};
    case AxisConversion::kYUpToZUp: return {x, -z, y};
    case AxisConversion::kZUpToYUp: return {x, z, -y};
  }
  return {x, y, z};
}

Vec3 convert(const Vec3& v, AxisConversion c);
Quat convert(const Quat& q, AxisConversion c);
/// Converts every rigid body's position and orientation in place.
void convert(FrameOfData& frame, AxisConversion c);

}  // namespace pogo::natnet
