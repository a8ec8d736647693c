#pragma once
// Latencies in bounded memory: a count per logarithmic bin (8 bins an octave, 1 us to about 70 s), so a client served
// for hours costs the same 200 counters. A percentile is the geometric centre of its bin: within 4.4 % of the true value.

#include <array>
#include <cstdint>

namespace pogo::foxglove_bridge {

class LatencyHistogram {
 public:
  static constexpr int kBinsPerOctave = 8;
  static constexpr int kBins = 26 * kBinsPerOctave;  ///< 1 us * 2^26: 67 s; longer ones go to the last bin

  /// One latency, ns; a negative one (clocks of two hosts, a stamp from the future) counts as the first bin.
  void add(std::int64_t ns);
  std::uint64_t count() const { return count_; }
  /// The q-quantile (0..1, nearest rank), ns; 0 when empty.
  double quantile_ns(double q) const;

 private:
  std::array<std::uint64_t, kBins> bins_{};
  std::uint64_t count_ = 0;
};

}  // namespace pogo::foxglove_bridge
