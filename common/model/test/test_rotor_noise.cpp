// The rotor noise is drawn once per noise.rotor_interval_s and held, so a run at dt/2 sees the noise of the run
// at dt: what a step-halving convergence check needs to compare the same physics.
#include <gtest/gtest.h>

#include "pogo/model/planar_plant.hpp"
#include "pogo/model/quad_plant.hpp"
#include "pogo/model/rotor_noise.hpp"
#include "sim_test_support.hpp"

namespace pogo::model {
namespace {

TEST(HeldRotorNoise, DrawsOncePerIntervalInRotorOrder) {
  GaussianSource rng(7);
  GaussianSource reference(7);
  HeldRotorNoise<2> noise(0.1, 1e-3);
  Eigen::Vector2d produced = Eigen::Vector2d::Zero();
  const Eigen::Vector2d command(1.0, 2.0);
  noise.produce(produced, command, 10.0, 0.0, 0.5e-3, rng);
  const double a = reference.standard_normal();
  const double b = reference.standard_normal();
  EXPECT_EQ(produced[0], 1.0 * (1.0 + 0.1 * a));
  EXPECT_EQ(produced[1], 2.0 * (1.0 + 0.1 * b));
  const Eigen::Vector2d first = produced;
  noise.produce(produced, command, 10.0, 0.0, 0.5e-3, rng);
  EXPECT_EQ(produced, first) << "held over the second half of the interval";
  noise.produce(produced, command, 10.0, 0.0, 0.5e-3, rng);
  EXPECT_EQ(produced[0], 1.0 * (1.0 + 0.1 * reference.standard_normal())) << "a new interval, a new draw";
  noise.restart();
  noise.produce(produced, command, 10.0, 0.0, 0.5e-3, rng);
  (void)reference.standard_normal();  // the second rotor's draw of the previous interval
  EXPECT_EQ(produced[0], 1.0 * (1.0 + 0.1 * reference.standard_normal())) << "restart: a draw at once";
}

TEST(HeldRotorNoise, WithoutNoiseNothingIsDrawnAndTheLimitsHold) {
  GaussianSource rng(3);
  GaussianSource reference(3);
  HeldRotorNoise<2> noise(0.0, 1e-3);
  Eigen::Vector2d produced = Eigen::Vector2d::Zero();
  noise.produce(produced, Eigen::Vector2d(-1.0, 20.0), 10.0, 0.0, 1e-3, rng);
  EXPECT_EQ(produced, Eigen::Vector2d(0.0, 10.0));
  EXPECT_EQ(rng.standard_normal(), reference.standard_normal()) << "no draw was made";
}

TEST(HeldRotorNoise, APlantAtHalfTheStepSeesTheSameNoise) {
  QuadParams p = test::quiet_quad();
  p.noise.rotor_sigma = 0.05;
  p.noise.rotor_interval_s = 1e-3;
  p.motor_time_constant_s = 0.0;  // the produced force is then the noisy command itself
  RigidState start;
  start.position_m.z() = 5.0;
  QuadPlant at_dt(p, Integrator::kRk4, 11);
  QuadPlant at_half(p, Integrator::kRk4, 11);
  at_dt.reset(start);
  at_half.reset(start);
  const Eigen::Vector4d command = Eigen::Vector4d::Constant(p.mass_kg * p.gravity_mps2 / 4.0);
  for (int k = 0; k < 200; ++k) {
    at_dt.step(command, 1e-3);
    at_half.step(command, 0.5e-3);
    EXPECT_EQ(at_half.rotor_forces_n(), at_dt.rotor_forces_n()) << "step " << k << ", first half";
    at_half.step(command, 0.5e-3);
    EXPECT_EQ(at_half.rotor_forces_n(), at_dt.rotor_forces_n()) << "step " << k << ", second half";
  }
  // Same forces at the same times: the two runs differ by the integration error only.
  EXPECT_NEAR((at_half.state().position_m - at_dt.state().position_m).norm(), 0.0, 1e-9);
}

}  // namespace
}  // namespace pogo::model
