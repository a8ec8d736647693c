#pragma once
// The float vectors NatNet puts on the wire, in Motive's frame (Y-up unless Motive is set to Z-up).

namespace pogo::natnet {

struct Vec3 {
  float x = 0.0f;
  float y = 0.0f;
  float z = 0.0f;
  bool operator==(const Vec3&) const = default;
};

/// Wire order x, y, z, w.
struct Quat {
  float x = 0.0f;
  float y = 0.0f;
  float z = 0.0f;
  float w = 1.0f;
  bool operator==(const Quat&) const = default;
};

}  // namespace pogo::natnet
