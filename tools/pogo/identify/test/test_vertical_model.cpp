#include <gtest/gtest.h>

#include "pogo/identify/vertical_model.hpp"
#include "pogo/model/quad_plant.hpp"

namespace pogo::identify {
namespace {

model::QuadParams plant() {
  model::QuadParams q;
  q.thrust_scale = 1.08;
  q.motor_time_constant_s = 0.03;
  q.pogo = {394.58, 0.8, 0.01788, 0.004, 0.2};
  return q;
}

// Falls from 0.35 m at a low thrust, bounces (onto the stop) and climbs: the reduced model against the 3-D plant.
TEST(VerticalModel, FollowsTheQuadPlantThroughABounce) {
  const model::QuadParams q = plant();
  model::QuadPlant quad(q, model::Integrator::kRk4, 1);
  model::RigidState s0;
  s0.position_m = Eigen::Vector3d(0.0, 0.0, 0.35);
  quad.reset(s0);
  const std::vector<double> cmd_t{0.0, 0.05, 0.33};
  const std::vector<double> cmd_f{0.30, 0.0, 0.40};
  const ThrustInput u(cmd_t, cmd_f, 0.0);
  std::vector<double> ts;
  std::vector<double> truth;
  for (int i = 0; i <= 600; ++i) {
    if (i % 5 == 0) {
      ts.push_back(i * 1e-3);
      truth.push_back(quad.state().position_m.z());
    }
    if (i < 600) quad.step(Eigen::Vector4d::Constant(u.at(i * 1e-3) / 4.0), 1e-3);
  }
  ASSERT_GT(quad.touchdowns(), 0);
  ASSERT_GT(quad.hard_stops(), 0);
  // The 3-D plant starts with its motors at rest on their lag: so does the model here.
  const VerticalTrace tr = simulate_vertical(VerticalParams::of(q), u, [](double) { return 1.0; }, 0.0, {0.35, 0.0, 0.0}, ts);
  ASSERT_EQ(tr.z_m.size(), truth.size());
  for (std::size_t i = 0; i < ts.size(); ++i) EXPECT_NEAR(tr.z_m[i], truth[i], 2e-5) << "at " << ts[i] << " s";
  EXPECT_EQ(tr.touchdowns, quad.touchdowns());
  EXPECT_EQ(tr.hard_stops, quad.hard_stops());
}

TEST(VerticalModel, RefusesInvalidParameters) {
  VerticalParams p;
  p.thrust_scale = -1.0;
  const ThrustInput u({0.0}, {0.3}, 0.0);
  EXPECT_THROW(simulate_vertical(p, u, [](double) { return 1.0; }, 0.0, {0.2, 0.0, -1.0}, {0.1}), std::invalid_argument);
}

TEST(ThrustInput, HoldsEachCommandFromItsStampPlusTheDelay) {
  const ThrustInput u({1.0, 2.0}, {0.1, 0.2}, 0.005);
  EXPECT_EQ(u.at(1.004), 0.0);
  EXPECT_EQ(u.at(1.006), 0.1);
  EXPECT_EQ(u.at(2.0051), 0.2);
  EXPECT_DOUBLE_EQ(u.next_change_after(1.5), 2.005);
}

}  // namespace
}  // namespace pogo::identify
