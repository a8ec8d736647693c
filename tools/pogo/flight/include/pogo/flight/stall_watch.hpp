#pragma once
// Whether the graph still answers, judged by what a flying tool took from it: its source's samples (the emulator's
// truth, or the vehicle's states) and each service's heartbeat (pogo/status). Time is the tool's own elapsed seconds at
// each take. A take that finds samples shows the source alive however long the tool was away from its readers (waiting
// for a goal's late answer, say: the samples wait in the readers); one that finds none leaves the source silent since
// the last take that found some. So only samples that really stopped count as a stall. Pure.

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace pogo::flight {

class StallWatch {
 public:
  /// stall_s: the source silent this long is a stall; a service's heartbeat, this plus heartbeat_margin_s.
  StallWatch(double stall_s, double heartbeat_margin_s);

  /// A take at now_s: whether it held samples of the source, and the services whose status it held.
  void took(double now_s, bool samples, const std::vector<std::string>& heartbeats);

  /// What fell silent, as the tool says it ("pogo-estimator has sent no status for 2.6 s: ..."); nullopt when all
  /// answer. source: what the samples come from ("the emulator's truth").
  std::optional<std::string> silent(double now_s, const std::string& source) const;

 private:
  double stall_s_;
  double heartbeat_margin_s_;
  std::map<std::string, double> heartbeats_;  ///< when each service's last status was taken
  std::optional<double> last_samples_s_;
};

}  // namespace pogo::flight
