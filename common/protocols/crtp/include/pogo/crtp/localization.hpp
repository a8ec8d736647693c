#pragma once
// Localization service (port 6; crtp_localization_service.c): motion-capture position and pose for the
// onboard estimator, and the older emergency-stop route.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "pogo/crtp/generic_setpoint.hpp"
#include "pogo/crtp/message.hpp"
#include "pogo/crtp/quaternion.hpp"

namespace pogo::crtp {

/// Channel 0 `<fff`.
struct ExternalPosition {
  static constexpr Route kRoute{Port::kLocalization, 0, std::nullopt, "external position"};
  Vec3f position_m{};
  bool operator==(const ExternalPosition&) const = default;
};

/// Channel 1 type 8 `<fffffff`: position and the attitude as four floats. The quaternion must be unit
/// (within kQuaternionNormTolerance) both ways: the estimator takes it as a rotation.
struct ExternalPose {
  static constexpr Route kRoute{Port::kLocalization, 1, 8, "external pose"};
  Vec3f position_m{};
  Quaternion attitude{};
  bool operator==(const ExternalPose&) const = default;
};

/// One vehicle in a packed pose: `{uint8 id; int16 x, y, z mm; uint32 compressed quaternion}`, 11 bytes.
/// The id is the last byte of the vehicle's radio address; the firmware takes the item whose id is its
/// own and passes the others to peer localization.
struct PackedPoseItem {
  std::uint8_t id = 0;
  Vec3f position_m{};  ///< +-32.767 m, rounded to mm
  Quaternion attitude{};
  bool operator==(const PackedPoseItem&) const = default;
};

inline constexpr std::size_t kPackedPoseItemBytes = 11;
/// (30 - 1 type byte) / 11.
inline constexpr std::size_t kMaxPackedPoseItems = 2;

/// Channel 1 type 9: one to kMaxPackedPoseItems items.
struct PackedPose {
  static constexpr Route kRoute{Port::kLocalization, 1, 9, "packed pose"};
  std::vector<PackedPoseItem> items;
  bool operator==(const PackedPose&) const = default;
};

/// `{uint8 id; int16 x, y, z mm}`, 7 bytes.
struct PackedPositionItem {
  std::uint8_t id = 0;
  Vec3f position_m{};  ///< +-32.767 m, rounded to mm
  bool operator==(const PackedPositionItem&) const = default;
};

inline constexpr std::size_t kPackedPositionItemBytes = 7;
/// 30 / 7; this channel has no type byte.
inline constexpr std::size_t kMaxPackedPositionItems = 4;

/// Channel 2: one to kMaxPackedPositionItems items.
struct PackedPosition {
  static constexpr Route kRoute{Port::kLocalization, 2, std::nullopt, "packed position"};
  std::vector<PackedPositionItem> items;
  bool operator==(const PackedPosition&) const = default;
};

/// Channel 1 type 3: the emergency stop as firmware before the supervisor port took it. Still honoured.
struct LocalizationEmergencyStop {
  static constexpr Route kRoute{Port::kLocalization, 1, 3, "localization emergency stop"};
  bool operator==(const LocalizationEmergencyStop&) const = default;
};

/// Channel 1 type 4: the matching emergency-stop watchdog kick.
struct LocalizationEmergencyStopWatchdog {
  static constexpr Route kRoute{Port::kLocalization, 1, 4, "localization emergency-stop watchdog"};
  bool operator==(const LocalizationEmergencyStopWatchdog&) const = default;
};

}  // namespace pogo::crtp
