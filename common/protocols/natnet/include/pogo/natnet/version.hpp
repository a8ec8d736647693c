#pragma once
// The NatNet bitstream versions this module speaks and the layout features that tell them apart.
//
// 3.0 and 3.1 share one layout (neither OptiTrack's PacketClient nor its Python client branches on the
// minor version of 3.x). 4.0 adds marker names to rigid-body descriptions. 4.1 adds a byte count after
// every list count of a frame, a byte size to every model description, the asset list and the
// precision (PTP) timestamp.

#include <array>
#include <cstdint>

#include "pogo/protocols/result.hpp"

namespace pogo::natnet {

/// major.minor.build.revision, the way SERVERINFO and CONNECT carry versions.
using VersionBytes = std::array<std::uint8_t, 4>;

enum class Bitstream : std::uint8_t { k3_0, k3_1, k4_0, k4_1 };

inline constexpr std::array<Bitstream, 4> kAllBitstreams{Bitstream::k3_0, Bitstream::k3_1, Bitstream::k4_0,
                                                         Bitstream::k4_1};

/// Only major.minor matter for the layout; build and revision are ignored. Anything but 3.0, 3.1, 4.0
/// and 4.1 is kBadVersion.
proto::Result<Bitstream> bitstream_from(const VersionBytes& v);
VersionBytes version_bytes(Bitstream b);
const char* bitstream_name(Bitstream b);

constexpr bool has_marker_names_in_descriptions(Bitstream b) { return b >= Bitstream::k4_0; }
/// Frame lists carry an int32 byte count after their count; model descriptions an int32 byte size.
constexpr bool has_byte_counts(Bitstream b) { return b >= Bitstream::k4_1; }
constexpr bool has_assets(Bitstream b) { return b >= Bitstream::k4_1; }
constexpr bool has_precision_timestamp(Bitstream b) { return b >= Bitstream::k4_1; }

}  // namespace pogo::natnet
