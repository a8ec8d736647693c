#pragma once
// Mocap poses for vehicles on Crazyradios, broadcast as Crazyswarm does: the poses of a frame's vehicles that share a
// dongle and channel go out packed crtp::kMaxPackedPoseItems to a packet on the broadcast address (no ACK, no
// retransmission: the next frame follows), and each Crazyflie takes the item whose id is the last byte of its own radio
// address. One broadcast per two vehicles and frame, instead of one acknowledged exchange per vehicle; the price is the
// packed form's millimetres and compressed quaternion (about 0.1 deg) instead of floats.

#include <cstdint>
#include <map>
#include <tuple>
#include <utility>
#include <vector>

#include "pogo/crtp/localization.hpp"
#include "pogo/crtp/packet.hpp"
#include "pogo/graph/samples.hpp"
#include "pogo/link/uri.hpp"

namespace pogo::radio_bridge {

/// The id a Crazyflie looks for in a packed pose: the last byte of its radio address.
inline std::uint8_t packed_pose_id(const link::RadioUri& uri) { return static_cast<std::uint8_t>(uri.address & 0xFF); }

/// Refuses (std::invalid_argument naming both vehicles) two vehicles on one channel and data rate whose addresses end in
/// the same byte: each would take the other's pose from a broadcast. Vehicles on other dongles count too, since a
/// broadcast reaches every Crazyflie on its channel.
void check_packed_pose_ids(const std::map<graph::VehicleId, link::RadioUri>& vehicles);

class PoseBroadcast {
 public:
  void add(const link::RadioUri& on, const crtp::PackedPoseItem& item);
  /// This frame's packets, each with a URI naming the dongle, channel and rate it goes out on; the batch is emptied.
  std::vector<std::pair<link::RadioUri, crtp::Packet>> take();

 private:
  using Air = std::tuple<int, int, link::DataRate>;  // dongle, channel, rate
  std::map<Air, std::vector<crtp::PackedPoseItem>> pending_;
};

}  // namespace pogo::radio_bridge
