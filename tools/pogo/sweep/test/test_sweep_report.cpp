// pogo sweep --check-convergence: the per-value comparison of the sweep at dt with the sweep at dt/2.
#include <gtest/gtest.h>

#include <cmath>

#include "pogo/sweep/sweep_report.hpp"

namespace pogo::cli {
namespace {

ValueSummary value(double v, double hover, double bounce) {
  ValueSummary s;
  s.value = v;
  s.hover_sum.mean = hover;
  s.hover_norm.mean = hover / 2;
  s.bounce_sum.mean = bounce;
  s.bounce_norm.mean = bounce / 2;
  return s;
}

TEST(SweepConvergence, EachMeanIsComparedWithTheHalfStepSweep) {
  const auto c = compare_sweeps({value(50, 10.0, 8.0), value(100, 10.0, 8.0)}, {value(50, 10.0, 8.0), value(100, 10.0, 8.08)});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].worst(), 0.0);
  EXPECT_EQ(c[1].value, 100);
  EXPECT_EQ(c[1].hover_sum, 0.0);
  EXPECT_NEAR(c[1].bounce_sum, 0.08 / 8.08, 1e-12);
  EXPECT_NEAR(c[1].bounce_norm, 0.04 / 4.04, 1e-12);
  EXPECT_NEAR(c[1].worst(), 0.08 / 8.08, 1e-12);
}

TEST(SweepConvergence, SweepsOfDifferentValuesAreRefused) {
  EXPECT_THROW(compare_sweeps({value(50, 1, 1)}, {value(100, 1, 1)}), std::invalid_argument);
  EXPECT_THROW(compare_sweeps({value(50, 1, 1)}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace pogo::cli
