#pragma once
// VRPN sends each tracker's report on its own (Motive: one tracker per rigid body), so one socket read holds any
// subset of the trackers, and a read that missed a tracker said nothing of its tracking. A mocap frame is what the
// trackers sent in one mocap period: reports are gathered until every bound vehicle has reported, or a report comes
// for a vehicle already in the frame (the next period has begun), or period_s has passed since the frame's first
// report; only then is a vehicle missing from it lost. Pure: time is the reads' arrival, passed in.

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "pogo/graph/ids.hpp"
#include "pogo/vrpn/tracker_client.hpp"

namespace pogo::mocap_bridge {

class VrpnFrames {
 public:
  /// Throws std::invalid_argument for no vehicles or a period that is not positive and finite.
  VrpnFrames(const std::vector<graph::VehicleId>& vehicles, double period_s);

  /// The reports of one read at now_ns; the frames they closed, in order (zero, one, or two when a report began the
  /// next period and completed it at once).
  std::vector<std::vector<vrpn::Pose>> add(const std::vector<vrpn::Pose>& reports, graph::StampNs now_ns);
  /// The frame whose period ran out by now_ns with vehicles still missing, if one is open.
  std::optional<std::vector<vrpn::Pose>> due(graph::StampNs now_ns);
  /// When the open frame's period runs out, if one is open (for the reader's wait).
  std::optional<graph::StampNs> deadline_ns() const;

 private:
  std::vector<vrpn::Pose> close();

  std::set<graph::VehicleId> vehicles_;
  std::int64_t period_ns_;
  std::map<std::uint32_t, vrpn::Pose> open_;  ///< by vehicle id, the newest report of the open frame
  graph::StampNs opened_ns_ = 0;
};

}  // namespace pogo::mocap_bridge
