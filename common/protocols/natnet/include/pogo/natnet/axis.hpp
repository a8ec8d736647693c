#pragma once
// Motive streams Y-up by default; the Crazyflie world is Z-up. Y-up -> Z-up is a +90 degree rotation
// about x: position (x, y, z) -> (x, -z, y) and the quaternion's vector part the same way,
// (qx, qy, qz, qw) -> (qx, -qz, qy, qw). kZUpToYUp is its inverse, for a server that emulates Motive.

#include "pogo/natnet/frame.hpp"
#include "pogo/natnet/geometry.hpp"

namespace pogo::natnet {

enum class AxisConversion { kNone, kYUpToZUp, kZUpToYUp };

Vec3 convert(const Vec3& v, AxisConversion c);
Quat convert(const Quat& q, AxisConversion c);
/// Converts every rigid body's position and orientation in place.
void convert(FrameOfData& frame, AxisConversion c);

}  // namespace pogo::natnet
