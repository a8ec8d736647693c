#pragma once
// Playback timing error: actual publish instant minus due instant, summarised as percentiles.

#include <cstdint>
#include <vector>

namespace pogo::play {

struct TimingSummary {
  std::uint64_t count = 0;
  double p50_us = 0.0;
  double p99_us = 0.0;
  double max_us = 0.0;
};

/// Nearest-rank percentiles of the errors (ns, may be negative: early). All zero when there are none.
TimingSummary summarize_timing(std::vector<std::int64_t> errors_ns);

}  // namespace pogo::play
