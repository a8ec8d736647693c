#include "pogo/crazyflie/felt_touchdown.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace pogo::crazyflie {
namespace {

constexpr std::int64_t kMs = 1'000'000;

TEST(FeltTouchdown, RefusesAThresholdAtOrBelowRestAndNonFinite) {
  EXPECT_THROW(FeltTouchdown(1.0), std::invalid_argument);
  EXPECT_THROW(FeltTouchdown(0.5), std::invalid_argument);
  EXPECT_THROW(FeltTouchdown(std::nan("")), std::invalid_argument);
  EXPECT_NO_THROW(FeltTouchdown(2.0));
}

TEST(FeltTouchdown, FeelsTheImpactOnlyOnceArmedAndSettled) {
  FeltTouchdown felt(2.0);
  EXPECT_FALSE(felt.on_sample(5.0, 0));  // not armed: no descent to end
  felt.arm(100 * kMs);
  // The rebound the descent began in still rings through the filter: not the touchdown.
  EXPECT_FALSE(felt.on_sample(4.0, 110 * kMs));
  EXPECT_FALSE(felt.on_sample(4.0, 149 * kMs));
  EXPECT_FALSE(felt.on_sample(0.9, 200 * kMs));         // the level sink
  EXPECT_FALSE(felt.on_sample(std::nan(""), 300 * kMs));  // ignored
  EXPECT_FALSE(felt.on_sample(1.99, 400 * kMs));
  EXPECT_TRUE(felt.on_sample(2.6, 500 * kMs));
  EXPECT_TRUE(felt.on_sample(0.0, 510 * kMs));  // felt stays felt
  ASSERT_TRUE(felt.felt_g());
  EXPECT_DOUBLE_EQ(*felt.felt_g(), 2.6);
}

TEST(FeltTouchdown, ArmingAgainForgetsTheLastImpact) {
  FeltTouchdown felt(2.0);
  felt.arm(0);
  EXPECT_TRUE(felt.on_sample(3.0, 60 * kMs));
  felt.arm(100 * kMs);
  EXPECT_FALSE(felt.felt_g());
  EXPECT_FALSE(felt.on_sample(1.0, 200 * kMs));
  felt.disarm();
  EXPECT_FALSE(felt.armed());
  EXPECT_FALSE(felt.on_sample(3.0, 300 * kMs));
}

}  // namespace
}  // namespace pogo::crazyflie
