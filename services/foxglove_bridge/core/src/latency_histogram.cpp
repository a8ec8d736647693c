#include "pogo/foxglove_bridge/latency_histogram.hpp"

#include <algorithm>
#include <cmath>

namespace pogo::foxglove_bridge {

void LatencyHistogram::add(std::int64_t ns) {
  const double us = static_cast<double>(ns) / 1000.0;
  const int bin = us <= 1.0 ? 0 : std::min(kBins - 1, static_cast<int>(std::log2(us) * kBinsPerOctave));
  ++bins_[static_cast<std::size_t>(bin)];
  ++count_;
}

double LatencyHistogram::quantile_ns(double q) const {
  if (count_ == 0) return 0.0;
  const auto rank = static_cast<std::uint64_t>(std::max(1.0, std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_))));
  std::uint64_t seen = 0;
  for (int b = 0; b < kBins; ++b) {
    seen += bins_[static_cast<std::size_t>(b)];
    if (seen >= rank) return 1000.0 * std::exp2((b + 0.5) / kBinsPerOctave);
  }
  return 1000.0 * std::exp2((kBins - 0.5) / kBinsPerOctave);
}

}  // namespace pogo::foxglove_bridge
