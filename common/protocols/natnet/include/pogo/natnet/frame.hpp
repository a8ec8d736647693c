#pragma once
// FRAMEOFDATA: one motion-capture frame. Only the rigid bodies and the timing suffix are kept; every
// other list (marker sets, unlabeled markers, skeletons, assets, labeled markers, force plates,
// devices) is walked, checked and counted, so a frame that carries them still decodes.
//
// Payload (little-endian; "[+bc]" = an int32 byte count of the list that follows, 4.1 only):
//   int32 frame; int32 n [+bc] marker sets {cstring name; int32 m; m x float[3]};
//   int32 n [+bc] unlabeled markers {float[3]}; int32 n [+bc] rigid bodies (38 bytes each, below);
//   int32 n [+bc] skeletons {int32 id; int32 m; m x rigid body}; (4.1) int32 n [+bc] assets
//   {int32 id; int32 m; m x rigid body; int32 k; k x marker}; int32 n [+bc] labeled markers
//   (26 bytes: int32 id, float[3], float size, int16 params, float residual); int32 n [+bc] force
//   plates and then devices {int32 id; int32 channels; each: int32 frames, frames x float};
//   uint32 timecode, uint32 timecode_sub, double timestamp, uint64 x 3 timestamps,
//   (4.1) uint32 precision seconds, uint32 precision fraction, int16 params, int32 end of data.

#include <cstdint>
#include <span>
#include <vector>

#include "pogo/natnet/geometry.hpp"
#include "pogo/natnet/message.hpp"
#include "pogo/natnet/version.hpp"

namespace pogo::natnet {

/// Rigid-body params bit 0: Motive tracked the body in this frame.
inline constexpr std::uint16_t kRigidBodyTrackingValid = 0x01;
/// Frame params bits: Motive is recording; the list of tracked models changed (fetch MODELDEF again).
inline constexpr std::uint16_t kFrameRecording = 0x01;
inline constexpr std::uint16_t kFrameModelsChanged = 0x02;

inline constexpr std::size_t kMaxRigidBodies = 4096;
/// Any other list: far above what fits in 64 KiB, so only the byte check below it ever bites.
inline constexpr std::size_t kMaxListItems = 65536;

/// int32 id, float[3] position, float[4] quaternion, float mean error, int16 params.
struct RigidBody {
  std::int32_t id = 0;
  Vec3 position_m;
  Quat orientation;
  float mean_error_m = 0.0f;  ///< mean marker residual
  std::uint16_t params = kRigidBodyTrackingValid;

  bool tracking_valid() const { return (params & kRigidBodyTrackingValid) != 0; }
  bool operator==(const RigidBody&) const = default;
};

/// How many items of each list the decoder walked over without keeping them.
struct SkippedCounts {
  std::size_t marker_sets = 0;
  std::size_t unlabeled_markers = 0;
  std::size_t skeletons = 0;
  std::size_t assets = 0;
  std::size_t labeled_markers = 0;
  std::size_t force_plates = 0;
  std::size_t devices = 0;
  bool operator==(const SkippedCounts&) const = default;
};

struct FrameTiming {
  std::uint32_t timecode = 0;      ///< SMPTE hh:mm:ss:ff packed one byte each
  std::uint32_t timecode_sub = 0;  ///< subframe
  double timestamp_s = 0.0;        ///< Motive software time since it started
  // Ticks of ServerInfo::high_res_clock_frequency_hz.
  std::uint64_t camera_mid_exposure_ticks = 0;
  std::uint64_t camera_data_received_ticks = 0;
  std::uint64_t transmit_ticks = 0;
  // 4.1 only (zero otherwise, and zero when Motive has no PTP source).
  std::uint32_t precision_timestamp_s = 0;
  std::uint32_t precision_timestamp_fraction = 0;  ///< fractional seconds as a fraction of 2^32
  bool operator==(const FrameTiming&) const = default;
};

struct FrameOfData {
  std::int32_t frame_number = 0;
  std::vector<RigidBody> rigid_bodies;
  SkippedCounts skipped;  ///< ignored by the encoder, which writes every other list empty
  FrameTiming timing;
  std::uint16_t params = 0;  ///< kFrameRecording | kFrameModelsChanged
  std::int32_t end_of_data = 0;
  bool operator==(const FrameOfData&) const = default;
};

/// Fails (kOversized) above kMaxRigidBodies or 65535 payload bytes.
proto::Result<Bytes> encode(const FrameOfData& frame, Bitstream v);
/// Decodes a whole datagram; every byte of the payload must belong to the frame.
proto::Result<FrameOfData> decode_frame(std::span<const std::uint8_t> datagram, Bitstream v);

}  // namespace pogo::natnet
