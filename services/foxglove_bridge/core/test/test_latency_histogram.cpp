#include "pogo/foxglove_bridge/latency_histogram.hpp"

#include <gtest/gtest.h>

namespace pogo::foxglove_bridge {
namespace {

TEST(LatencyHistogram, QuantilesAreWithinTheBinsWidthOfTheTrueValues) {
  LatencyHistogram h;
  EXPECT_EQ(h.quantile_ns(0.5), 0.0);
  for (int i = 1; i <= 1000; ++i) h.add(i * 10'000LL);  // 10 us .. 10 ms, evenly
  EXPECT_EQ(h.count(), 1000u);
  EXPECT_NEAR(h.quantile_ns(0.5), 5'000'000.0, 0.045 * 5'000'000.0);
  EXPECT_NEAR(h.quantile_ns(0.99), 9'900'000.0, 0.045 * 9'900'000.0);
  EXPECT_LE(h.quantile_ns(0.0), 15'000.0);
}

TEST(LatencyHistogram, NegativeAndHugeLatenciesLandInTheEndBins) {
  LatencyHistogram h;
  h.add(-5);
  h.add(1'000'000'000'000'000LL);
  EXPECT_LT(h.quantile_ns(0.5), 1'100.0);
  EXPECT_GT(h.quantile_ns(1.0), 60e9);
}

}  // namespace
}  // namespace pogo::foxglove_bridge
