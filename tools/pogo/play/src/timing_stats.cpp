#include "pogo/play/timing_stats.hpp"

#include <algorithm>
#include <cmath>

namespace pogo::play {

TimingSummary summarize_timing(std::vector<std::int64_t> errors_ns) {
  TimingSummary s;
  s.count = errors_ns.size();
  if (errors_ns.empty()) return s;
  std::sort(errors_ns.begin(), errors_ns.end());
  const auto rank = [&](double q) {
    const auto n = static_cast<double>(errors_ns.size());
    const auto index = static_cast<std::size_t>(std::max(0.0, std::ceil(q * n) - 1.0));
    return static_cast<double>(errors_ns[std::min(index, errors_ns.size() - 1)]) * 1e-3;
  };
  s.p50_us = rank(0.50);
  s.p99_us = rank(0.99);
  s.max_us = static_cast<double>(errors_ns.back()) * 1e-3;
  return s;
}

}  // namespace pogo::play
