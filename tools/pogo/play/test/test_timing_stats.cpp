// Nearest-rank percentiles of the playback timing error.
#include <gtest/gtest.h>

#include "pogo/play/timing_stats.hpp"

namespace pogo::play {
namespace {

TEST(TimingStats, NearestRankPercentilesInMicroseconds) {
  std::vector<std::int64_t> errors_ns;
  for (int i = 100; i >= 1; --i) errors_ns.push_back(i * 1000);  // 1..100 us, unsorted
  const TimingSummary s = summarize_timing(errors_ns);
  EXPECT_EQ(s.count, 100u);
  EXPECT_DOUBLE_EQ(s.p50_us, 50.0);
  EXPECT_DOUBLE_EQ(s.p99_us, 99.0);
  EXPECT_DOUBLE_EQ(s.max_us, 100.0);
}

TEST(TimingStats, OneLateOutlierShowsInTheMaximumOnly) {
  std::vector<std::int64_t> errors_ns(1000, 20'000);
  errors_ns[500] = 3'000'000;
  errors_ns[7] = -1'500;  // early (a clock step)
  const TimingSummary s = summarize_timing(errors_ns);
  EXPECT_DOUBLE_EQ(s.p50_us, 20.0);
  EXPECT_DOUBLE_EQ(s.p99_us, 20.0);
  EXPECT_DOUBLE_EQ(s.max_us, 3000.0);
}

TEST(TimingStats, NoErrorsGiveZeros) {
  const TimingSummary s = summarize_timing({});
  EXPECT_EQ(s.count, 0u);
  EXPECT_EQ(s.max_us, 0.0);
  EXPECT_DOUBLE_EQ(summarize_timing({7'000}).p99_us, 7.0);
}

}  // namespace
}  // namespace pogo::play
