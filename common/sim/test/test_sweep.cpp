// The sweep: the study's grid, seeds, and independence from the thread count.
#include <gtest/gtest.h>

#include <set>

#include "pogo/sim/sweep.hpp"
#include "sim_test_support.hpp"

namespace pogo {
namespace {

TEST(Sweep, GridIsTheOriginalStudys) {
  using sim::Factor;
  EXPECT_EQ(sim::factor_values(Factor::kNoise).size(), 21u);
  EXPECT_EQ(sim::factor_values(Factor::kSpring).size(), 31u);
  EXPECT_EQ(sim::factor_values(Factor::kDamping).size(), 21u);
  EXPECT_EQ(sim::factor_values(Factor::kHeight).size(), 21u);
  EXPECT_DOUBLE_EQ(sim::factor_values(Factor::kNoise).back(), 1.0);
  EXPECT_DOUBLE_EQ(sim::factor_values(Factor::kSpring).back(), 1550.0);
  EXPECT_DOUBLE_EQ(sim::factor_values(Factor::kDamping).back(), 10.0);
  EXPECT_NEAR(sim::factor_values(Factor::kHeight).back(), 6.3, 1e-12);
  const sim::PlanarStudy noisy = sim::with_factor(test::planar_study(), Factor::kNoise, 0.2);
  EXPECT_DOUBLE_EQ(noisy.vehicle.noise.ground_sigma_rad, 1.0);
  EXPECT_THROW(sim::parse_factor("wind"), std::invalid_argument);
}

TEST(Sweep, SeedsDifferAcrossRunsAndValues) {
  std::set<std::uint64_t> seeds;
  for (int v = 0; v < 31; ++v) {
    for (int r = 0; r < 20; ++r) seeds.insert(sim::run_seed(0, sim::Factor::kSpring, v, r));
  }
  EXPECT_EQ(seeds.size(), 31u * 20u);
}

TEST(Sweep, ResultsDoNotDependOnTheThreadCount) {
  sim::PlanarStudy base = test::planar_study();
  base.scenario.t_final_s = 8.0;
  sim::SweepRequest req;
  req.factors = {sim::Factor::kDamping};
  req.runs = 2;
  req.threads = 1;
  const auto one = sim::run_sweep(base, req);
  req.threads = 2;
  const auto two = sim::run_sweep(base, req);
  ASSERT_EQ(one.size(), two.size());
  ASSERT_EQ(one.size(), 21u * 2u * 2u);
  int with_bounces = 0;
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].result.energy_sum_newton_s, two[i].result.energy_sum_newton_s);  // bit-identical
    EXPECT_EQ(one[i].result.energy_norm_newton_s, two[i].result.energy_norm_newton_s);
    EXPECT_EQ(one[i].result.bounces, two[i].result.bounces);
    if (one[i].result.bounces > 0) ++with_bounces;
  }
  EXPECT_GT(with_bounces, 0) << "the sample sweep should contain bounces";
}

}  // namespace
}  // namespace pogo
