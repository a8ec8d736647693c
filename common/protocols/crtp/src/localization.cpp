#include "pogo/crtp/localization.hpp"

#include "fields.hpp"

namespace pogo::crtp {

namespace detail {

template <class Io>
void describe(Io& io, ExternalPosition& m) {
  f32x3(io, m.position_m, "position_m");
}

template <class Io>
void describe(Io& io, ExternalPose& m) {
  f32x3(io, m.position_m, "position_m");
  io.quat_f32(m.attitude, "attitude");
}

template <class Io>
void describe(Io& io, PackedPose& m) {
  io.items(m.items, kPackedPoseItemBytes, kMaxPackedPoseItems, [](auto& item_io, PackedPoseItem& item) {
    item_io.u8(item.id);
    i16x3(item_io, item.position_m, kMilliPerUnit, "position_m");
    item_io.quat_packed(item.attitude, "attitude");
  });
}

template <class Io>
void describe(Io& io, PackedPosition& m) {
  io.items(m.items, kPackedPositionItemBytes, kMaxPackedPositionItems, [](auto& item_io, PackedPositionItem& item) {
    item_io.u8(item.id);
    i16x3(item_io, item.position_m, kMilliPerUnit, "position_m");
  });
}

template <class Io>
void describe(Io&, LocalizationEmergencyStop&) {}

template <class Io>
void describe(Io&, LocalizationEmergencyStopWatchdog&) {}

}  // namespace detail

POGO_CRTP_MESSAGE(ExternalPosition);
POGO_CRTP_MESSAGE(ExternalPose);
POGO_CRTP_MESSAGE(PackedPose);
POGO_CRTP_MESSAGE(PackedPosition);
POGO_CRTP_MESSAGE(LocalizationEmergencyStop);
POGO_CRTP_MESSAGE(LocalizationEmergencyStopWatchdog);

}  // namespace pogo::crtp
