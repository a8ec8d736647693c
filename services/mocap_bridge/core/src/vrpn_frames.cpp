#include "pogo/mocap_bridge/vrpn_frames.hpp"

#include <cmath>
#include <stdexcept>

namespace pogo::mocap_bridge {

VrpnFrames::VrpnFrames(const std::vector<graph::VehicleId>& vehicles, double period_s)
    : vehicles_(vehicles.begin(), vehicles.end()) {
  if (vehicles_.empty()) throw std::invalid_argument("VrpnFrames: no vehicles");
  if (!(std::isfinite(period_s) && period_s > 0.0)) throw std::invalid_argument("VrpnFrames: the period must be positive and finite");
  period_ns_ = static_cast<std::int64_t>(std::llround(period_s * 1e9));
}

std::vector<vrpn::Pose> VrpnFrames::close() {
  std::vector<vrpn::Pose> frame;
  frame.reserve(open_.size());
  for (auto& [id, pose] : open_) frame.push_back(pose);
  open_.clear();
  return frame;
}

std::vector<std::vector<vrpn::Pose>> VrpnFrames::add(const std::vector<vrpn::Pose>& reports, graph::StampNs now_ns) {
  std::vector<std::vector<vrpn::Pose>> closed;
  if (auto late = due(now_ns)) closed.push_back(std::move(*late));
  for (const vrpn::Pose& r : reports) {
    if (!vehicles_.count(static_cast<graph::VehicleId>(r.vehicle_id))) continue;  // the client routes bound trackers only
    if (open_.count(r.vehicle_id)) closed.push_back(close());  // its next report: the next period has begun
    if (open_.empty()) opened_ns_ = now_ns;
    open_[r.vehicle_id] = r;
    if (open_.size() == vehicles_.size()) closed.push_back(close());
  }
  return closed;
}

std::optional<std::vector<vrpn::Pose>> VrpnFrames::due(graph::StampNs now_ns) {
  if (open_.empty() || now_ns - opened_ns_ < period_ns_) return std::nullopt;
  return close();
}

std::optional<graph::StampNs> VrpnFrames::deadline_ns() const {
  if (open_.empty()) return std::nullopt;
  return opened_ns_ + period_ns_;
}

}  // namespace pogo::mocap_bridge
