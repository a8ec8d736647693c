// The vehicle's log timestamps on this process's clock.
#include <gtest/gtest.h>

#include "pogo/radio_bridge/log_clock.hpp"

namespace pogo::radio_bridge {
namespace {

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kBoot = 1'000'000'000'000;  // this clock when the vehicle's reads 0

TEST(LogClock, TwoBlocksReadTogetherKeepTheirOwnTimes) {
  LogClock c;
  EXPECT_EQ(c.stamp(100, kBoot + 102 * kMs), kBoot + 102 * kMs);  // received 2 ms after it was made
  EXPECT_EQ(c.stamp(110, kBoot + 112 * kMs), kBoot + 112 * kMs);
  EXPECT_EQ(c.stamp(120, kBoot + 122 * kMs), kBoot + 122 * kMs);
  // The next two are read in one sweep, at 142 ms: about 10 ms apart, as the vehicle made them, not one stamp for both.
  const auto a = c.stamp(130, kBoot + 142 * kMs);
  const auto b = c.stamp(140, kBoot + 142 * kMs);
  EXPECT_NEAR(static_cast<double>(a - kBoot) / kMs, 132.0, 0.3) << "the 2 ms delay, grown by kDriftAllowance of 20 ms";
  EXPECT_EQ(b, kBoot + 142 * kMs);
  EXPECT_NEAR(static_cast<double>(b - a) / kMs, 10.0, 0.3);
}

TEST(LogClock, TheSmallestDelaySetsTheOffsetAndAStampIsNeverAfterItsReceipt) {
  LogClock c;
  c.stamp(0, kBoot + 5 * kMs);  // a late first block
  const auto s = c.stamp(10, kBoot + 11 * kMs);
  EXPECT_EQ(s, kBoot + 11 * kMs) << "1 ms is the smallest delay seen so far";
  for (std::uint32_t t = 20; t < 200; t += 10) {
    const std::int64_t receipt = kBoot + (t + 1 + t % 3) * kMs;
    EXPECT_LE(c.stamp(t, receipt), receipt);
  }
}

TEST(LogClock, StampsKeepTheirOrderWhateverTheDelays) {
  // A first block received late, then bursts and stalls: every stamp at or before its receipt, each after the one before.
  LogClock c;
  std::int64_t receipt = kBoot + 45 * kMs;
  std::int64_t previous = 0;
  std::uint64_t r = 12345;
  for (std::uint32_t t = 0; t < 5000; t += 10) {
    r = r * 6364136223846793005ULL + 1442695040888963407ULL;
    const std::int64_t made = kBoot + static_cast<std::int64_t>(t) * kMs;
    receipt = std::max(receipt, made + static_cast<std::int64_t>(1 + (r >> 33) % 40) * kMs);  // 1 .. 40 ms late, in order
    const auto s = c.stamp(t, receipt);
    EXPECT_LE(s, receipt + 16) << "block " << t << ": a burst's nanoseconds at most";
    EXPECT_GT(s, previous) << "block " << t;
    previous = s;
  }
}

TEST(LogClock, FollowsAVehicleClockThatRunsSlow) {
  // The vehicle's clock loses 0.5 % (an emulator behind real time): its delay grows 5 ms a second.
  LogClock c;
  std::int64_t lag_ns = 0;
  for (std::uint32_t t = 0; t <= 10'000; t += 10) {
    const std::int64_t receipt = kBoot + static_cast<std::int64_t>(t) * kMs * 1005 / 1000 + kMs;
    lag_ns = receipt - c.stamp(t, receipt);
  }
  EXPECT_LT(lag_ns, 1 * kMs) << "within kDriftAllowance the mapping keeps up";
}

TEST(LogClock, UnwrapsThe24BitTimestampAndStartsOverOnAReboot) {
  LogClock c;
  const std::uint32_t last = LogClock::kTimestampModulo - 5;
  const std::int64_t at = kBoot + static_cast<std::int64_t>(last) * kMs;
  EXPECT_EQ(c.stamp(last, at + kMs), at + kMs);
  EXPECT_EQ(c.stamp(5, at + 11 * kMs), at + 11 * kMs) << "10 ms later across the wrap";
  // A timestamp back by less than half the range is another boot: a fresh mapping, not a jump of 4.66 h.
  const std::int64_t later = at + 20'000 * kMs;
  EXPECT_EQ(c.stamp(3, later), later);
}

}  // namespace
}  // namespace pogo::radio_bridge
