#include <gtest/gtest.h>

#include "pogo/radio_bridge/command_owner.hpp"

namespace pogo::radio_bridge {
namespace {

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kT0 = 1'700'000'000'000'000'000;

WriterId writer(std::uint8_t n) {
  WriterId w{};
  w[15] = n;
  return w;
}

TEST(CommandOwner, TheFirstWriterOwnsAndASecondIsRefused) {
  CommandOwner o(500 * kMs);
  EXPECT_EQ(o.offer(writer(1), kT0), CommandOwner::Verdict::kFirst);
  for (int i = 1; i < 100; ++i) {
    EXPECT_EQ(o.offer(writer(1), kT0 + i * 16 * kMs), CommandOwner::Verdict::kOwner);
    EXPECT_EQ(o.offer(writer(2), kT0 + i * 16 * kMs + kMs), CommandOwner::Verdict::kRefused);
  }
  EXPECT_EQ(o.refused(), 99u);
  EXPECT_EQ(*o.owner(), writer(1));
}

TEST(CommandOwner, ASilentOwnerIsReplacedOnlyAfterTheReleaseTime) {
  CommandOwner o(500 * kMs);
  ASSERT_EQ(o.offer(writer(1), kT0), CommandOwner::Verdict::kFirst);
  EXPECT_EQ(o.offer(writer(2), kT0 + 499 * kMs), CommandOwner::Verdict::kRefused);
  EXPECT_EQ(o.offer(writer(2), kT0 + 500 * kMs), CommandOwner::Verdict::kTookOver);
  EXPECT_EQ(*o.owner(), writer(2));
  // The old owner coming back is now the intruder.
  EXPECT_EQ(o.offer(writer(1), kT0 + 510 * kMs), CommandOwner::Verdict::kRefused);
}

}  // namespace
}  // namespace pogo::radio_bridge
