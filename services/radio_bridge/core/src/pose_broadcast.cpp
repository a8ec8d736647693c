#include "pogo/radio_bridge/pose_broadcast.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "pogo/crtp/codec.hpp"

namespace pogo::radio_bridge {

void check_packed_pose_ids(const std::map<graph::VehicleId, link::RadioUri>& vehicles) {
  std::map<std::tuple<int, link::DataRate, std::uint8_t>, graph::VehicleId> owner;
  for (const auto& [id, uri] : vehicles) {
    const auto [at, fresh] = owner.try_emplace({uri.channel, uri.rate, packed_pose_id(uri)}, id);
    if (!fresh) {
      throw std::invalid_argument("pose_broadcast: vehicles " + std::to_string(at->second) + " and " + std::to_string(id) +
                                  " are on channel " + std::to_string(uri.channel) + " at one data rate and their radio addresses end in the same byte (" +
                                  std::to_string(packed_pose_id(uri)) + "): a packed pose could not tell them apart");
    }
  }
}

void PoseBroadcast::add(const link::RadioUri& on, const crtp::PackedPoseItem& item) {
  pending_[{on.device, on.channel, on.rate}].push_back(item);
}

std::vector<std::pair<link::RadioUri, crtp::Packet>> PoseBroadcast::take() {
  std::vector<std::pair<link::RadioUri, crtp::Packet>> out;
  for (auto& [air, items] : pending_) {
    link::RadioUri on;
    std::tie(on.device, on.channel, on.rate) = air;
    for (std::size_t i = 0; i < items.size(); i += crtp::kMaxPackedPoseItems) {
      crtp::PackedPose m;
      m.items.assign(items.begin() + static_cast<std::ptrdiff_t>(i),
                     items.begin() + static_cast<std::ptrdiff_t>(std::min(items.size(), i + crtp::kMaxPackedPoseItems)));
      // Every item was encoded alone when the core accepted it, so the packet encodes.
      if (auto p = crtp::encode(m)) out.emplace_back(on, std::move(*p));
    }
  }
  pending_.clear();
  return out;
}

}  // namespace pogo::radio_bridge
