#include "pogo/flight/stall_watch.hpp"

#include "seconds_text.hpp"

namespace pogo::flight {

StallWatch::StallWatch(double stall_s, double heartbeat_margin_s) : stall_s_(stall_s), heartbeat_margin_s_(heartbeat_margin_s) {}

void StallWatch::took(double now_s, bool samples, const std::vector<std::string>& heartbeats) {
  for (const std::string& who : heartbeats) heartbeats_[who] = now_s;
  if (samples) last_samples_s_ = now_s;
}

std::optional<std::string> StallWatch::silent(double now_s, const std::string& source) const {
  for (const auto& [who, at] : heartbeats_) {
    if (now_s - at > stall_s_ + heartbeat_margin_s_) {
      return who + " has sent no status for " + seconds(now_s - at) + " s: it died or stalled (see the graph's log)";
    }
  }
  if (last_samples_s_ && now_s - *last_samples_s_ > stall_s_) {
    return "no sample from " + source + " for " + seconds(now_s - *last_samples_s_) + " s: the graph died or stalled";
  }
  return std::nullopt;
}

}  // namespace pogo::flight
