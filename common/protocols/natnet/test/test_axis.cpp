// Y-up -> Z-up conversion of positions and orientations.
#include <gtest/gtest.h>

#include <cmath>

#include "pogo/natnet/axis.hpp"

namespace pogo::natnet {
namespace {

/// q v q* for a unit quaternion (x, y, z, w).
Vec3 rotate(const Quat& q, const Vec3& v) {
  // t = 2 (q_vec x v); v' = v + w t + q_vec x t
  const float tx = 2 * (q.y * v.z - q.z * v.y);
  const float ty = 2 * (q.z * v.x - q.x * v.z);
  const float tz = 2 * (q.x * v.y - q.y * v.x);
  return {v.x + q.w * tx + (q.y * tz - q.z * ty), v.y + q.w * ty + (q.z * tx - q.x * tz),
          v.z + q.w * tz + (q.x * ty - q.y * tx)};
}

void expect_near(const Vec3& a, const Vec3& b) {
  EXPECT_NEAR(a.x, b.x, 1e-5f);
  EXPECT_NEAR(a.y, b.y, 1e-5f);
  EXPECT_NEAR(a.z, b.z, 1e-5f);
}

TEST(Axis, YUpToZUpMovesTheUpAxis) {
  EXPECT_EQ(convert(Vec3{1, 2, 3}, AxisConversion::kYUpToZUp), (Vec3{1, -3, 2}));
  EXPECT_EQ(convert(Quat{0.1f, 0.2f, 0.3f, 0.9f}, AxisConversion::kYUpToZUp), (Quat{0.1f, -0.3f, 0.2f, 0.9f}));
  // Motive's up (+y) becomes +z; its +z (towards the viewer) becomes -y.
  EXPECT_EQ(convert(Vec3{0, 1, 0}, AxisConversion::kYUpToZUp), (Vec3{0, 0, 1}));
  EXPECT_EQ(convert(Vec3{0, 0, 1}, AxisConversion::kYUpToZUp), (Vec3{0, -1, 0}));
}

TEST(Axis, NoneLeavesEverythingAlone) {
  EXPECT_EQ(convert(Vec3{1, 2, 3}, AxisConversion::kNone), (Vec3{1, 2, 3}));
  EXPECT_EQ(convert(Quat{0.1f, 0.2f, 0.3f, 0.9f}, AxisConversion::kNone), (Quat{0.1f, 0.2f, 0.3f, 0.9f}));
}

TEST(Axis, ZUpToYUpUndoesIt) {
  const Vec3 p{0.25f, -1.5f, 4.0f};
  const Quat q{0.5f, -0.5f, 0.5f, 0.5f};
  EXPECT_EQ(convert(convert(p, AxisConversion::kYUpToZUp), AxisConversion::kZUpToYUp), p);
  EXPECT_EQ(convert(convert(q, AxisConversion::kZUpToYUp), AxisConversion::kYUpToZUp), q);
}

TEST(Axis, ConvertedOrientationRotatesConvertedVectors) {
  // A yaw about Motive's vertical (+y) must become a yaw about +z.
  const float h = std::sqrt(0.5f);
  const Quat yaw_90_y{0, h, 0, h};
  const Quat converted = convert(yaw_90_y, AxisConversion::kYUpToZUp);
  EXPECT_NEAR(converted.z, h, 1e-6f);
  const Vec3 v{1, 0.5f, -2};
  expect_near(convert(rotate(yaw_90_y, v), AxisConversion::kYUpToZUp),
              rotate(converted, convert(v, AxisConversion::kYUpToZUp)));
}

TEST(Axis, ConvertsEveryRigidBodyOfAFrame) {
  FrameOfData f;
  f.rigid_bodies.push_back(RigidBody{1, {1, 2, 3}, {0, 0, 0, 1}, 0, 1});
  f.rigid_bodies.push_back(RigidBody{2, {4, 5, 6}, {0.6f, 0, 0.8f, 0}, 0, 1});
  convert(f, AxisConversion::kYUpToZUp);
  EXPECT_EQ(f.rigid_bodies[0].position_m, (Vec3{1, -3, 2}));
  EXPECT_EQ(f.rigid_bodies[1].position_m, (Vec3{4, -6, 5}));
  EXPECT_EQ(f.rigid_bodies[1].orientation, (Quat{0.6f, -0.8f, 0, 0}));
}

}  // namespace
}  // namespace pogo::natnet
