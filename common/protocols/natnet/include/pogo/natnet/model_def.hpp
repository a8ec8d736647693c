#pragma once
// MODELDEF (data descriptions): int32 count, then per description int32 type, (4.1) int32 byte size
// of the body, and the body. Rigid-body descriptions (type 1) are kept; marker sets (0), skeletons (2),
// force plates (3), devices (4), cameras (5) and (4.1) assets (6) are walked and counted. In 4.1 a
// type this module does not know is skipped by its byte size; before 4.1 it cannot be, and is an error.
//
// Rigid-body body: cstring name, int32 id, int32 parent id, float[3] offset, int32 n markers,
// n x float[3] marker offsets, n x int32 active labels, (4.0+) n x cstring marker names.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "pogo/natnet/geometry.hpp"
#include "pogo/natnet/message.hpp"
#include "pogo/natnet/version.hpp"

namespace pogo::natnet {

enum class DescriptionType : std::int32_t {
  kMarkerSet = 0,
  kRigidBody = 1,
  kSkeleton = 2,
  kForcePlate = 3,
  kDevice = 4,
  kCamera = 5,
  kAsset = 6,
};

inline constexpr std::size_t kMaxDescriptions = 4096;
inline constexpr std::size_t kMaxMarkersPerRigidBody = 4096;

struct RigidBodyMarker {
  Vec3 offset_m;                 ///< in the body's frame
  std::int32_t active_label = 0;  ///< required active-marker label, 0 for passive markers
  std::string name;              ///< 4.0+; dropped when encoding 3.x
  bool operator==(const RigidBodyMarker&) const = default;
};

struct RigidBodyDescription {
  std::string name;
  std::int32_t id = 0;
  std::int32_t parent_id = -1;  ///< -1: no parent
  Vec3 offset_m;                ///< from the parent
  std::vector<RigidBodyMarker> markers;
  bool operator==(const RigidBodyDescription&) const = default;
};

struct ModelDef {
  std::vector<RigidBodyDescription> rigid_bodies;
  std::size_t skipped_descriptions = 0;  ///< ignored by the encoder, which writes rigid bodies only
  bool operator==(const ModelDef&) const = default;

  /// The description with this streaming id, or nullptr.
  const RigidBodyDescription* find(std::int32_t id) const;
};

/// Fails (kOutOfRange) on names over 255 characters, (kOversized) above the limits or 65535 bytes.
proto::Result<Bytes> encode(const ModelDef& model, Bitstream v);
proto::Result<ModelDef> decode_model_def(std::span<const std::uint8_t> datagram, Bitstream v);

}  // namespace pogo::natnet
