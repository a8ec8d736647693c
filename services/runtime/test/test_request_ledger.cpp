#include <gtest/gtest.h>

#include "pogo/service/rate_limiter.hpp"
#include "pogo/service/request_ledger.hpp"

namespace pogo::service {
namespace {

TEST(RequestLedger, RemembersAnswersByRequestId) {
  RequestLedger l;
  EXPECT_FALSE(l.find(7));
  l.record(7, {false, "goal z 100 m is above limits.goal_max_m 2.5 m"});
  l.record(8, {true, ""});
  ASSERT_TRUE(l.find(7));
  EXPECT_FALSE(l.find(7)->accepted);
  EXPECT_EQ(l.find(7)->reason, "goal z 100 m is above limits.goal_max_m 2.5 m");
  EXPECT_TRUE(l.find(8)->accepted);
}

TEST(RequestLedger, TheFirstAnswerStands) {
  RequestLedger l;
  l.record(1, {true, ""});
  l.record(1, {false, "later"});
  EXPECT_TRUE(l.find(1)->accepted);
  EXPECT_EQ(l.size(), 1u);
}

TEST(RequestLedger, ForgetsTheOldestBeyondItsCapacity) {
  RequestLedger l(3);
  for (std::uint64_t id = 1; id <= 5; ++id) l.record(id, {true, ""});
  EXPECT_EQ(l.size(), 3u);
  EXPECT_FALSE(l.find(1));
  EXPECT_FALSE(l.find(2));
  EXPECT_TRUE(l.find(3));
  EXPECT_TRUE(l.find(5));
}

TEST(RateLimiter, OnePerPeriodAndCountsTheRest) {
  RateLimiter r(1'000);
  EXPECT_TRUE(r.allow(0));
  EXPECT_EQ(r.suppressed(), 0u);
  EXPECT_FALSE(r.allow(10));
  EXPECT_FALSE(r.allow(999));
  EXPECT_TRUE(r.allow(1'000));
  EXPECT_EQ(r.suppressed(), 2u);
  EXPECT_TRUE(r.allow(5'000));
  EXPECT_EQ(r.suppressed(), 0u);
}

}  // namespace
}  // namespace pogo::service
