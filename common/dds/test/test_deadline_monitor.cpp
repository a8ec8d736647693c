#include "pogo/dds/deadline_monitor.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace pogo::dds {
namespace {

constexpr std::int64_t kPeriod = 33'333'333;
const DeadlineMonitor::Instance kOne{1};
const DeadlineMonitor::Instance kTwo{2};

TEST(DeadlineMonitor, SamplesWithinThePeriodMissNothing) {
  DeadlineMonitor m(kPeriod);
  for (std::int64_t t = 0; t < 100 * 16'666'667; t += 16'666'667) m.on_sample(kOne, t);
  EXPECT_EQ(m.misses(100 * 16'666'667), 0u);
}

TEST(DeadlineMonitor, EveryWholePeriodOfSilenceIsOneMiss) {
  DeadlineMonitor m(kPeriod);
  m.on_sample(kOne, 0);
  EXPECT_EQ(m.misses(kPeriod - 1), 0u);
  EXPECT_EQ(m.misses(kPeriod), 1u);
  EXPECT_EQ(m.misses(3 * kPeriod + 5), 3u);
  EXPECT_EQ(m.misses(3 * kPeriod + 6), 3u) << "asking again counts nothing twice";
  m.on_sample(kOne, 3 * kPeriod + 10);  // the silence ends; a new period starts at the sample
  EXPECT_EQ(m.misses(4 * kPeriod + 9), 3u);
  EXPECT_EQ(m.misses(4 * kPeriod + 10), 4u);
}

TEST(DeadlineMonitor, SettlingOnlyAtTheNextSampleCountsTheSame) {
  DeadlineMonitor lazy(kPeriod);
  DeadlineMonitor eager(kPeriod);
  lazy.on_sample(kOne, 0);
  eager.on_sample(kOne, 0);
  for (std::int64_t t = 1'000'000; t < 5 * kPeriod; t += 1'000'000) (void)eager.misses(t);
  lazy.on_sample(kOne, 5 * kPeriod);
  eager.on_sample(kOne, 5 * kPeriod);
  EXPECT_EQ(lazy.misses(5 * kPeriod), eager.misses(5 * kPeriod));
  EXPECT_EQ(lazy.misses(5 * kPeriod), 5u);
}

TEST(DeadlineMonitor, InstancesAreCountedApartAndOnlyAfterTheirFirstSample) {
  DeadlineMonitor m(kPeriod);
  EXPECT_EQ(m.misses(10 * kPeriod), 0u) << "no instance yet: nothing is due";
  m.on_sample(kOne, 10 * kPeriod);
  m.on_sample(kTwo, 10 * kPeriod);
  for (int k = 1; k <= 4; ++k) m.on_sample(kOne, 10 * kPeriod + k * kPeriod / 2);  // vehicle 1 keeps coming
  EXPECT_EQ(m.misses(12 * kPeriod), 2u) << "vehicle 2 silent for two periods";
}

TEST(DeadlineMonitor, NoDeadlineMissesNothingAndANegativeOneIsRefused) {
  DeadlineMonitor none;
  none.on_sample(kOne, 0);
  EXPECT_EQ(none.misses(1'000'000'000'000), 0u);
  EXPECT_THROW(DeadlineMonitor(-1), std::invalid_argument);
}

TEST(DeadlineMonitor, AnHourOfSilenceIsCountedAtOnce) {
  DeadlineMonitor m(kPeriod);
  m.on_sample(kOne, 0);
  EXPECT_EQ(m.misses(3600LL * 1'000'000'000), 3600LL * 1'000'000'000 / kPeriod);
}

}  // namespace
}  // namespace pogo::dds
