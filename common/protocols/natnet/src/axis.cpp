#include "pogo/natnet/axis.hpp"

namespace pogo::natnet {

Vec3 convert(const Vec3& v, AxisConversion c) {
  const auto [x, y, z] = convert_xyz(v.x, v.y, v.z, c);
  return {x, y, z};
}

Quat convert(const Quat& q, AxisConversion c) {
  // A rotation's quaternion vector part turns like a position; w is unchanged.
  const Vec3 axis = convert(Vec3{q.x, q.y, q.z}, c);
  return {axis.x, axis.y, axis.z, q.w};
}

void convert(FrameOfData& frame, AxisConversion c) {
  for (RigidBody& b : frame.rigid_bodies) {
    b.position_m = convert(b.position_m, c);
    b.orientation = convert(b.orientation, c);
  }
}

}  // namespace pogo::natnet
