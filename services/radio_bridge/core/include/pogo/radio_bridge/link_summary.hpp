#pragma once
// The link's statistics, summarised for publishing: the totals, and the loss over the window since the
// previous summary (the totals alone hide a link that is getting worse).

#include <cstdint>
#include <optional>

#include "pogo/graph/samples.hpp"
#include "pogo/link/link.hpp"

namespace pogo::radio_bridge {

struct LinkSummary {
  link::LinkStats total;
  double window_s = 0.0;             ///< since the previous summary (0 for the first)
  std::uint64_t window_sent = 0;
  std::uint64_t window_lost = 0;
  std::uint64_t window_retries = 0;
  double window_loss_ratio = 0.0;    ///< lost / sent in the window; 0 when nothing was sent
  double window_sent_per_s = 0.0;
};

class LinkSummariser {
 public:
  /// Totals that go backwards (a reopened link) start a new window from zero.
  LinkSummary summarise(graph::StampNs now_ns, const link::LinkStats& stats);

 private:
  struct Sample {
    graph::StampNs stamp_ns;
    link::LinkStats stats;
  };
  std::optional<Sample> previous_;
};

}  // namespace pogo::radio_bridge
