#include "pogo/radio_bridge/link_summary.hpp"

#include "pogo/graph/stamps.hpp"

namespace pogo::radio_bridge {
namespace {

std::uint64_t delta(std::uint64_t now, std::uint64_t before) { return now >= before ? now - before : now; }

}  // namespace

LinkSummary LinkSummariser::summarise(graph::StampNs now_ns, const link::LinkStats& stats) {
  LinkSummary out;
  out.total = stats;
  if (previous_ && now_ns > previous_->stamp_ns) {
    const link::LinkStats& before = previous_->stats;
    const bool reset = stats.sent < before.sent;
    out.window_s = 1e-9 * static_cast<double>(graph::diff_ns(now_ns, previous_->stamp_ns));
    out.window_sent = reset ? stats.sent : delta(stats.sent, before.sent);
    out.window_lost = reset ? stats.lost : delta(stats.lost, before.lost);
    out.window_retries = reset ? stats.retries : delta(stats.retries, before.retries);
    out.window_sent_per_s = static_cast<double>(out.window_sent) / out.window_s;
    if (out.window_sent > 0) {
      out.window_loss_ratio = static_cast<double>(out.window_lost) / static_cast<double>(out.window_sent);
    }
  }
  previous_ = Sample{now_ns, stats};
  return out;
}

}  // namespace pogo::radio_bridge
