#include "pogo/service/clock_offsets.hpp"

#include <algorithm>

namespace pogo::service {

std::int64_t ClockExchange::offset_ns() const {
  if (same_host_offset_ns) return *same_host_offset_ns;
  // Halved separately: the sum of two differences of epoch nanoseconds cannot overflow, their halves' sum is exact to 1 ns.
  return (peer_received_ns - sent_ns) / 2 + (peer_sent_ns - received_ns) / 2;
}

std::int64_t ClockExchange::round_trip_ns() const {
  return same_host_offset_ns ? 0 : (received_ns - sent_ns) - (peer_sent_ns - peer_received_ns);
}

bool ClockExchange::plausible() const {
  const std::int64_t wire = (received_ns - sent_ns) - (peer_sent_ns - peer_received_ns);
  return wire >= 0 && sent_ns > 0 && peer_received_ns > 0 && received_ns >= sent_ns && peer_sent_ns >= peer_received_ns;
}

bool ClockOffsets::add(const std::string& peer, const ClockExchange& e) {
  if (!e.plausible()) {
    ++implausible_;
    return false;
  }
  auto& w = peers_[peer].window;
  // A restarted peer, or one that moved to or from this host: its old exchanges say nothing of its clock now.
  if (!w.empty() && (w.back().peer_instance != e.peer_instance ||
                     w.back().same_host_offset_ns.has_value() != e.same_host_offset_ns.has_value())) {
    w.clear();
  }
  w.push_back(e);
  while (w.size() > kWindow) w.pop_front();
  return true;
}

OffsetEstimate ClockOffsets::best(const std::string& name, const Peer& p) {
  const auto it = std::min_element(p.window.begin(), p.window.end(),
                                   [](const ClockExchange& a, const ClockExchange& b) { return a.round_trip_ns() < b.round_trip_ns(); });
  // A peer on this host: the newest anchors' difference (exact; it changes only when the peer restarts after a step).
  const ClockExchange& e = p.window.back().same_host_offset_ns ? p.window.back() : *it;
  return {name, e.offset_ns(), e.round_trip_ns(), static_cast<std::uint32_t>(p.window.size()), p.window.back().received_ns,
          e.same_host_offset_ns.has_value()};
}

std::optional<OffsetEstimate> ClockOffsets::estimate(const std::string& peer, std::int64_t now_ns) const {
  const auto it = peers_.find(peer);
  if (it == peers_.end() || it->second.window.empty() || now_ns - it->second.window.back().received_ns > kForgetAfterNs) {
    return std::nullopt;
  }
  return best(it->first, it->second);
}

}  // namespace pogo::service
