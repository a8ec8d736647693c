// Physics of the planar plants: closed forms, conservation, unilateral contact, integrator order.
#include <gtest/gtest.h>

#include <cmath>

#include "pogo/model/notebook_plant.hpp"
#include "pogo/model/planar_plant.hpp"
#include "sim_test_support.hpp"

namespace pogo {
namespace {

using model::Integrator;
using model::PlanarPlant;
using model::PlanarState;

const Eigen::Vector2d kOff = Eigen::Vector2d::Zero();

double mechanical_energy(const PlanarPlant& plant) {
  const auto& p = plant.params();
  const PlanarState s = plant.state();
  double e = 0.5 * p.mass_kg * (s.vx_mps * s.vx_mps + s.vz_mps * s.vz_mps) +
             0.5 * p.inertia_kgm2 * s.omega_radps * s.omega_radps + p.mass_kg * p.gravity_mps2 * s.z_m;
  if (plant.contact().in_contact) {
    const double d = plant.contact().spring_length_m - p.pogo.rest_length_m;
    e += 0.5 * p.pogo.spring_k_npm * d * d;
  }
  return e;
}

TEST(PlanarPlant, FreeFallMatchesClosedForm) {
  const double dt = 1e-3;
  const double z0 = 10.0;
  const double vx = 0.7;
  for (Integrator integ : {Integrator::kRk4, Integrator::kEuler}) {
    PlanarPlant plant(test::quiet_planar(), integ, 1);
    plant.reset(PlanarState{0.0, z0, 0.0, vx, 0.0, 0.0});
    for (int k = 0; k < 1000; ++k) plant.step(kOff, dt);
    const double t = 1.0;
    const double g = plant.params().gravity_mps2;
    // RK4 is exact for constant acceleration; forward Euler lags by g dt t / 2.
    const double euler_lag = integ == Integrator::kEuler ? 0.5 * g * dt * t : 0.0;
    EXPECT_NEAR(plant.state().z_m, z0 - 0.5 * g * t * t + euler_lag, 1e-9);
    EXPECT_NEAR(plant.state().vz_mps, -g * t, 1e-9);
    EXPECT_NEAR(plant.state().x_m, vx * t, 1e-9);
    EXPECT_FALSE(plant.contact().in_contact);
  }
}

TEST(PlanarPlant, UndampedBounceConservesEnergyAndReturnsToDropHeight) {
  model::PlanarParams p = test::quiet_planar();
  p.pogo.damping_nspm = 0.0;
  PlanarPlant plant(p, Integrator::kRk4, 1);
  const double z0 = 0.3;
  plant.reset(PlanarState{0.0, z0, 0.0, 0.0, 0.0, 0.0});
  const double e0 = mechanical_energy(plant);
  double worst = 0.0;
  double apex = 0.0;
  bool rebounded = false;
  for (int k = 0; k < 600; ++k) {  // fall 0.226 s, contact 35 ms, climb back 0.226 s
    plant.step(kOff, 1e-3);
    worst = std::max(worst, std::abs(mechanical_energy(plant) - e0) / e0);
    if (plant.touchdowns() == 1 && !plant.contact().in_contact) {
      rebounded = true;
      apex = std::max(apex, plant.state().z_m);
    }
  }
  EXPECT_EQ(plant.touchdowns(), 1);
  EXPECT_EQ(plant.hard_stops(), 0);
  EXPECT_TRUE(rebounded);
  EXPECT_LT(worst, 0.005);
  EXPECT_NEAR(apex, z0, 0.005 * z0);
}

TEST(PlanarPlant, EulerBounceErrorIsFirstOrderInTheStep) {
  // Forward Euler gains energy on the spring by about (omega dt)^2 per step; halving dt halves the
  // error of a whole bounce. This is the paper's integrator, kept for reproduction.
  model::PlanarParams p = test::quiet_planar();
  p.pogo.damping_nspm = 0.0;
  const auto bounce_error = [&](int steps_per_ms) {
    PlanarPlant plant(p, Integrator::kEuler, 1);
    plant.reset(PlanarState{0.0, 0.3, 0.0, 0.0, 0.0, 0.0});
    const double e0 = mechanical_energy(plant);
    for (int k = 0; k < 300 * steps_per_ms; ++k) plant.step(kOff, 1e-3 / steps_per_ms);
    EXPECT_EQ(plant.touchdowns(), 1);
    EXPECT_FALSE(plant.contact().in_contact);
    return std::abs(mechanical_energy(plant) - e0) / e0;
  };
  const double ratio = bounce_error(1) / bounce_error(2);
  EXPECT_NEAR(ratio, 2.0, 0.5);
}

TEST(PlanarPlant, FastImpactDoesNotTunnel) {
  // 8 m/s is 8 mm per 1 ms step against 40 mm of spring travel: the hard stop must catch it.
  PlanarPlant plant(test::quiet_planar(), Integrator::kEuler, 1);
  plant.reset(PlanarState{0.0, 0.1, 0.0, 0.0, -8.0, 0.0});
  double lowest = 1.0;
  for (int k = 0; k < 200; ++k) {
    plant.step(kOff, 1e-3);
    lowest = std::min(lowest, plant.state().z_m);
  }
  EXPECT_EQ(plant.touchdowns(), 1);
  EXPECT_GE(plant.hard_stops(), 1);
  EXPECT_GE(lowest, plant.params().pogo.min_length_m - 1e-9);
  EXPECT_FALSE(plant.crashed());
}

TEST(PlanarPlant, TiltedPogoTipsOverAndTheGroundNeverPulls) {
  const model::PlanarParams p = test::quiet_planar();
  PlanarPlant plant(p, Integrator::kRk4, 1);
  const double tilt = 0.15;
  plant.reset(PlanarState{0.0, p.pogo.rest_length_m * std::cos(tilt) + 1e-4, tilt, 0.0, 0.0, 0.0});
  double last_tilt = tilt;
  bool monotonic = true;
  double min_normal = 1e9;
  int contact_steps = 0;
  for (int k = 0; k < 5000 && !plant.crashed(); ++k) {
    plant.step(kOff, 1e-3);
    if (plant.contact().in_contact) {
      ++contact_steps;
      min_normal = std::min(min_normal, plant.contact().ground_force_n.y());
      if (plant.state().theta_rad < last_tilt - 1e-9) monotonic = false;
      last_tilt = plant.state().theta_rad;
    }
  }
  EXPECT_GE(plant.touchdowns(), 1);
  EXPECT_GT(contact_steps, 100);
  EXPECT_TRUE(monotonic) << "an inverted pendulum about the foot falls further every step";
  EXPECT_GE(min_normal, 0.0) << "the ground pushed back with a pull";
  EXPECT_TRUE(plant.crashed() || std::abs(plant.state().theta_rad) > 1.0);
}

TEST(PlanarPlant, HoverThrustHoldsStill) {
  const model::PlanarParams p = test::quiet_planar();
  PlanarPlant plant(p, Integrator::kRk4, 1);
  plant.reset(PlanarState{0.2, 0.8, 0.0, 0.0, 0.0, 0.0});
  const double half = 0.5 * p.mass_kg * p.gravity_mps2;
  for (int k = 0; k < 2000; ++k) plant.step(Eigen::Vector2d(half, half), 1e-3);
  EXPECT_NEAR(plant.state().z_m, 0.8, 1e-9);
  EXPECT_NEAR(plant.state().x_m, 0.2, 1e-12);
  EXPECT_NEAR(plant.state().theta_rad, 0.0, 1e-12);
}

TEST(PlanarPlant, Rk4ConvergesAtFourthOrderAndEulerAtFirst) {
  const model::PlanarParams p = test::quiet_planar();
  const Eigen::Vector2d push(0.30, 0.26);  // climbing while turning
  const auto final_x = [&](Integrator integ, int steps) {
    PlanarPlant plant(p, integ, 1);
    plant.reset(PlanarState{0.0, 2.0, 0.1, 0.5, 0.0, 0.0});
    for (int k = 0; k < steps; ++k) plant.step(push, 1.0 / steps);
    return plant.state().x_m;
  };
  const double truth = final_x(Integrator::kRk4, 20000);
  const double rk4_ratio =
      std::abs(final_x(Integrator::kRk4, 250) - truth) / std::abs(final_x(Integrator::kRk4, 500) - truth);
  const double euler_ratio =
      std::abs(final_x(Integrator::kEuler, 1000) - truth) / std::abs(final_x(Integrator::kEuler, 2000) - truth);
  EXPECT_NEAR(rk4_ratio, 16.0, 3.0);
  EXPECT_NEAR(euler_ratio, 2.0, 0.3);
}

TEST(PlanarPlant, RejectsBadInputWithClearErrors) {
  PlanarPlant plant(test::quiet_planar(), Integrator::kRk4, 1);
  EXPECT_THROW(plant.step(Eigen::Vector2d(NAN, 0.0), 1e-3), std::invalid_argument);
  EXPECT_THROW(plant.step(kOff, 0.0), std::invalid_argument);
  EXPECT_THROW(plant.reset(PlanarState{0.0, 0.01, 0.0, 0.0, 0.0, 0.0}), std::invalid_argument);
  model::PlanarParams bad = test::quiet_planar();
  bad.pogo.min_length_m = 0.2;
  EXPECT_THROW(PlanarPlant(bad, Integrator::kRk4, 1), std::invalid_argument);
}

TEST(PlanarPlant, RotorLimitsAndLagApply) {
  model::PlanarParams p = test::quiet_planar();
  p.motor_time_constant_s = 0.02;
  PlanarPlant plant(p, Integrator::kRk4, 1);
  plant.reset(PlanarState{0.0, 3.0, 0.0, 0.0, 0.0, 0.0});
  plant.step(Eigen::Vector2d(5.0, -1.0), 1e-3);
  EXPECT_NEAR(plant.rotor_forces_n()[0], p.rotor_force_max_n * (1.0 - std::exp(-1e-3 / 0.02)), 1e-12);
  EXPECT_DOUBLE_EQ(plant.rotor_forces_n()[1], 0.0);
}

TEST(NotebookPlant, BottomOutReversesWithRestitution) {
  const model::PlanarParams p = test::quiet_planar();
  model::NotebookPlanarPlant plant(p, 1);
  plant.reset(PlanarState{0.0, 0.009, 0.0, 0.0, -1.0, 0.0});
  plant.step(kOff, 1e-3);
  EXPECT_EQ(plant.hard_stops(), 1);
  EXPECT_GT(plant.state().vz_mps, 0.2);  // +0.2 from the restitution, plus the spring's push
  EXPECT_NEAR(plant.state().z_m, 0.009 + 0.2 * 1e-3, 1e-12) << "the position moves with the reversed velocity";
}

TEST(NotebookPlant, TheSpringCanPullAsInTheAuthorsSimulator) {
  model::NotebookPlanarPlant plant(test::quiet_planar(), 1);
  plant.reset(PlanarState{0.0, 0.045, 0.0, 0.0, 2.0, 0.0});
  plant.step(kOff, 1e-3);
  plant.step(kOff, 1e-3);
  EXPECT_TRUE(plant.contact().in_contact);
  EXPECT_LT(plant.contact().spring_force_n, 0.0);
}

}  // namespace
}  // namespace pogo

namespace pogo {
namespace {

double foot_height(const model::PlanarPlant& plant) {
  const model::PlanarState s = plant.state();
  return s.z_m - plant.contact().spring_length_m * std::max(std::cos(s.theta_rad), 0.0);
}

TEST(PlanarPlant, AFootStartingOnTheGroundTouchesDownAtOnce) {
  model::PlanarPlant plant(test::quiet_planar(), model::Integrator::kRk4, 1);
  plant.reset(model::PlanarState{0.0, plant.params().pogo.rest_length_m, 0.0, 0.0, 0.0, 0.0});
  double lowest = 1.0;
  for (int k = 0; k < 300; ++k) {
    plant.step(Eigen::Vector2d::Zero(), 1e-3);
    lowest = std::min(lowest, plant.state().z_m);
  }
  EXPECT_GE(plant.touchdowns(), 1);
  EXPECT_GE(lowest, plant.params().pogo.min_length_m - 1e-9);
}

TEST(PlanarPlant, ATumblingLandingNeverPutsTheFootOrBodyUnderground) {
  // Lift-off while rotating swings the foot back down: it must touch again, not sink.
  model::PlanarPlant plant(test::quiet_planar(), model::Integrator::kRk4, 1);
  plant.reset(model::PlanarState{0.0, 0.06, 0.3, 0.0, -0.5, 2.0});
  double lowest_foot = 1.0;
  for (int k = 0; k < 3000 && !plant.crashed(); ++k) {
    plant.step(Eigen::Vector2d::Zero(), 1e-3);
    if (!plant.contact().in_contact) lowest_foot = std::min(lowest_foot, foot_height(plant));
    ASSERT_GT(plant.state().z_m, -1e-9) << "the body went underground at step " << k;
  }
  EXPECT_GE(plant.touchdowns(), 1);
  EXPECT_GT(lowest_foot, -1e-3) << "the foot sank into the ground in flight";
}

TEST(PlanarPlant, ACrashCutsTheMotors) {
  model::PlanarPlant plant(test::quiet_planar(), model::Integrator::kRk4, 1);
  plant.reset(model::PlanarState{0.0, 0.5, 2.0, 0.0, 0.0, 0.0});  // upside down: the body lands first
  for (int k = 0; k < 1000; ++k) plant.step(Eigen::Vector2d(0.1, 0.1), 1e-3);
  EXPECT_TRUE(plant.crashed());
  EXPECT_EQ(plant.rotor_forces_n().norm(), 0.0);
  EXPECT_GE(plant.state().z_m, -1e-9);
}

}  // namespace
}  // namespace pogo
