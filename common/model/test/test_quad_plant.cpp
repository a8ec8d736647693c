// Physics of the 3-D plant.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "pogo/model/quad_plant.hpp"
#include "pogo/model/rotor_allocation.hpp"
#include "sim_test_support.hpp"

namespace pogo {
namespace {

using model::Integrator;
using model::QuadPlant;
using model::RigidState;

const Eigen::Vector4d kOff = Eigen::Vector4d::Zero();

double mechanical_energy(const QuadPlant& plant) {
  const auto& p = plant.params();
  const RigidState s = plant.state();
  const Eigen::Vector3d& w = s.angular_velocity_radps;
  double e = 0.5 * p.mass_kg * s.velocity_mps.squaredNorm() + 0.5 * w.dot(p.inertia_kgm2.cwiseProduct(w)) +
             p.mass_kg * p.gravity_mps2 * s.position_m.z();
  if (plant.contact().in_contact) {
    const double d = plant.contact().spring_length_m - p.pogo.rest_length_m;
    e += 0.5 * p.pogo.spring_k_npm * d * d;
  }
  return e;
}

RigidState at(const Eigen::Vector3d& r, const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
  RigidState s;
  s.position_m = r;
  s.attitude = q;
  return s;
}

TEST(QuadPlant, FreeFallMatchesClosedForm) {
  QuadPlant plant(test::quiet_quad(), Integrator::kRk4, 1);
  RigidState s = at({1.0, 2.0, 10.0});
  s.velocity_mps = {0.3, -0.2, 1.0};
  s.angular_velocity_radps = {0.0, 0.0, 2.0};
  plant.reset(s);
  for (int k = 0; k < 1000; ++k) plant.step(kOff, 1e-3);
  const double g = plant.params().gravity_mps2;
  EXPECT_NEAR(plant.state().position_m.z(), 10.0 + 1.0 - 0.5 * g, 1e-9);
  EXPECT_NEAR(plant.state().position_m.x(), 1.3, 1e-9);
  EXPECT_NEAR(plant.state().velocity_mps.z(), 1.0 - g, 1e-9);
  // A free spin about a principal axis stays a spin about it.
  const double yaw = 2.0 * std::atan2(plant.state().attitude.z(), plant.state().attitude.w());
  EXPECT_NEAR(std::remainder(yaw - 2.0, 2.0 * M_PI), 0.0, 1e-9);
}

TEST(QuadPlant, UndampedBounceConservesEnergyAndReturnsToDropHeight) {
  model::QuadParams p = test::quiet_quad();
  p.pogo.damping_nspm = 0.0;
  QuadPlant plant(p, Integrator::kRk4, 1);
  const double z0 = p.pogo.rest_length_m + 0.08;  // the spring takes it without reaching the stop
  plant.reset(at({0.0, 0.0, z0}));
  const double e0 = mechanical_energy(plant);
  double worst = 0.0;
  double apex = 0.0;
  for (int k = 0; k < 350; ++k) {  // fall 0.128 s, contact 29 ms, climb back 0.128 s
    plant.step(kOff, 1e-3);
    worst = std::max(worst, std::abs(mechanical_energy(plant) - e0) / e0);
    if (plant.touchdowns() == 1 && !plant.contact().in_contact) apex = std::max(apex, plant.state().position_m.z());
  }
  EXPECT_EQ(plant.touchdowns(), 1);
  EXPECT_EQ(plant.hard_stops(), 0);
  EXPECT_LT(worst, 0.005);
  EXPECT_NEAR(apex, z0, 0.005 * z0);
}

TEST(QuadPlant, TiltedPogoTipsOverAndTheGroundNeverPulls) {
  const model::QuadParams p = test::quiet_quad();
  QuadPlant plant(p, Integrator::kRk4, 1);
  const double tilt = 0.15;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(tilt, Eigen::Vector3d(1.0, 1.0, 0.0).normalized()));
  plant.reset(at({0.0, 0.0, p.pogo.rest_length_m * std::cos(tilt) + 1e-4}, q));
  double min_normal = 1e9;
  double max_tilt = 0.0;
  int contact_steps = 0;
  for (int k = 0; k < 3000 && !plant.crashed(); ++k) {
    plant.step(kOff, 1e-3);
    max_tilt = std::max(max_tilt, std::acos((plant.state().attitude * Eigen::Vector3d::UnitZ()).z()));
    if (plant.contact().in_contact) {
      ++contact_steps;
      min_normal = std::min(min_normal, plant.contact().ground_force_n.z());
    }
  }
  EXPECT_GE(plant.touchdowns(), 1);
  EXPECT_GT(contact_steps, 20);
  EXPECT_GE(min_normal, 0.0);
  EXPECT_GT(max_tilt, 1.0) << "the vehicle should have fallen over";
}

TEST(QuadPlant, HoverThrustHoldsStill) {
  const model::QuadParams p = test::quiet_quad();
  QuadPlant plant(p, Integrator::kRk4, 1);
  plant.reset(at({0.0, 0.0, 0.5}));
  const double quarter = 0.25 * p.mass_kg * p.gravity_mps2;
  for (int k = 0; k < 2000; ++k) plant.step(Eigen::Vector4d::Constant(quarter), 1e-3);
  EXPECT_NEAR(plant.state().position_m.z(), 0.5, 1e-9);
  EXPECT_NEAR(plant.state().angular_velocity_radps.norm(), 0.0, 1e-12);
  // What its accelerometer feels: the rotors' weight along the body axis, 1 g.
  EXPECT_NEAR((plant.specific_force_mps2(plant.state()) - Eigen::Vector3d(0.0, 0.0, p.gravity_mps2)).norm(), 0.0, 1e-9);
}

TEST(QuadPlant, TheThrustScaleMultipliesTheCommand) {
  // The rotors give thrust_scale times their command: at 1.1 a command of m g / 1.1 holds, at 1.0 one of m g.
  for (const double scale : {1.0, 1.1}) {
    model::QuadParams p = test::quiet_quad();
    p.thrust_scale = scale;
    QuadPlant plant(p, Integrator::kRk4, 1);
    plant.reset(at({0.0, 0.0, 0.5}));
    const double quarter = 0.25 * p.mass_kg * p.gravity_mps2 / scale;
    for (int k = 0; k < 2000; ++k) plant.step(Eigen::Vector4d::Constant(quarter), 1e-3);
    EXPECT_NEAR(plant.state().position_m.z(), 0.5, 1e-9) << "scale " << scale;
    EXPECT_NEAR(plant.rotor_forces_n().sum(), p.mass_kg * p.gravity_mps2, 1e-15) << "the real force, scale " << scale;
  }
  // The unscaled hover command on a 1.1 plant climbs: 10 % over the weight is 0.1 g up, 0.2 m in 2 s.
  model::QuadParams p = test::quiet_quad();
  p.thrust_scale = 1.1;
  QuadPlant plant(p, Integrator::kRk4, 1);
  plant.reset(at({0.0, 0.0, 0.5}));
  for (int k = 0; k < 2000; ++k) plant.step(Eigen::Vector4d::Constant(0.25 * p.mass_kg * p.gravity_mps2), 1e-3);
  EXPECT_NEAR(plant.state().position_m.z(), 0.5 + 0.5 * 0.1 * p.gravity_mps2 * 4.0, 1e-6);
  // The limit acts on the real force: a command at the limit gives the limit, not 1.1 times it.
  plant.step(Eigen::Vector4d::Constant(p.rotor_force_max_n), 1e-3);
  EXPECT_EQ(plant.rotor_forces_n(), Eigen::Vector4d::Constant(p.rotor_force_max_n));
}

TEST(QuadPlant, TheSpecificForceIsEveryForceButGravityInTheBodyFrame) {
  const model::QuadParams p = test::quiet_quad();
  QuadPlant plant(p, Integrator::kRk4, 1);
  // (Hovering it is 1 g: HoverThrustHoldsStill.) Falling with the motors off: nothing.
  plant.reset(at({0.0, 0.0, 0.5}));
  plant.step(kOff, 1e-3);
  EXPECT_NEAR(plant.specific_force_mps2(plant.state()).norm(), 0.0, 1e-12);
  // Dropped onto the spring: the ground pushes, well above 1 g at the deepest.
  plant.reset(at({0.0, 0.0, 0.1}));
  double peak = 0.0;
  for (int k = 0; k < 300; ++k) {
    plant.step(kOff, 1e-3);
    peak = std::max(peak, plant.specific_force_mps2(plant.state()).z());
  }
  EXPECT_GT(peak, 3.0 * p.gravity_mps2);
}

TEST(QuadPlant, RotorDragSlowsASidewaysGlideAtTheRateOfFoerstersModel) {
  model::QuadParams p = test::quiet_quad();
  p.rotor_drag_kgprad = Eigen::Vector3d(9.1785e-7, 9.1785e-7, 10.311e-7);
  QuadPlant plant(p, Integrator::kRk4, 1);
  RigidState s = at({0.0, 0.0, 0.5});
  s.velocity_mps = Eigen::Vector3d(1.0, 0.0, 0.0);
  plant.reset(s);
  const double quarter = 0.25 * p.mass_kg * p.gravity_mps2;
  // Level with hover thrust the glide decays as exp(-c t / m), c = K_x * 4 omega, omega = sqrt(f / k_f).
  const double c = p.rotor_drag_kgprad.x() * 4.0 * std::sqrt(quarter / p.thrust_coefficient_npradps2);
  for (int k = 0; k < 1000; ++k) plant.step(Eigen::Vector4d::Constant(quarter), 1e-3);
  EXPECT_NEAR(plant.state().velocity_mps.x(), std::exp(-c * 1.0 / p.mass_kg), 1e-6);
  EXPECT_NEAR(plant.state().position_m.z(), 0.5, 1e-9) << "no vertical drag without vertical speed";
  // Without drag the glide keeps its speed.
  QuadPlant free(test::quiet_quad(), Integrator::kRk4, 1);
  free.reset(s);
  for (int k = 0; k < 1000; ++k) free.step(Eigen::Vector4d::Constant(quarter), 1e-3);
  EXPECT_NEAR(free.state().velocity_mps.x(), 1.0, 1e-12);
}

TEST(QuadPlant, RotorDragTakesEnergyOutOfABounce) {
  model::QuadParams p = test::quiet_quad();
  const auto drop = [](const model::QuadParams& params) {
    QuadPlant plant(params, Integrator::kRk4, 1);
    plant.reset(at({0.0, 0.0, 0.5}));
    double top = 0.0;
    bool touched = false;
    const double eighth = 0.125 * params.mass_kg * params.gravity_mps2;  // rotors spinning at half the weight
    for (int k = 0; k < 1500; ++k) {
      plant.step(Eigen::Vector4d::Constant(eighth), 1e-3);
      touched = touched || plant.contact().in_contact;
      if (touched && !plant.contact().in_contact) top = std::max(top, plant.state().position_m.z());
    }
    return top;
  };
  const double without = drop(p);
  p.rotor_drag_kgprad = Eigen::Vector3d(9.1785e-7, 9.1785e-7, 10.311e-7);
  const double with = drop(p);
  EXPECT_GT(without, 0.0);
  EXPECT_LT(with, without) << "the rebound is lower with drag";
}

TEST(QuadPlant, RotorDragActsInContactToo) {
  // The foot 0.1 mm above the ground at 1 m/s down: the flight lasts 0.1 ms, in which drag moves the speed by about
  // 2e-5 m/s and so the compression by about 2e-7 m; what it changes beyond that is its work in contact.
  model::QuadParams p = test::quiet_quad();
  const auto deepest = [](const model::QuadParams& params) {
    QuadPlant plant(params, Integrator::kRk4, 1);
    RigidState s = at({0.0, 0.0, params.pogo.rest_length_m + 0.0001});
    s.velocity_mps = Eigen::Vector3d(0.0, 0.0, -1.0);
    plant.reset(s);
    const double quarter = 0.25 * params.mass_kg * params.gravity_mps2;
    double shortest = params.pogo.rest_length_m;
    for (int k = 0; k < 40; ++k) {
      plant.step(Eigen::Vector4d::Constant(quarter), 1e-3);
      if (plant.contact().in_contact) shortest = std::min(shortest, plant.contact().spring_length_m);
    }
    return shortest;
  };
  const double without = deepest(p);
  p.rotor_drag_kgprad = Eigen::Vector3d(9.1785e-7, 9.1785e-7, 10.311e-7);
  const double with = deepest(p);
  // Drag at 1 m/s and hover rotor speeds: c_z = 10.311e-7 * 4 * 1901 = 7.8e-3 N/(m/s) against a spring of 394.58 N/m
  // on 33 g: the compression (about 9 mm) shrinks by a few tenths of a percent.
  EXPECT_GT(with, without + 5e-6) << "a shallower compression (1.3e-5 m with drag in contact, 2e-7 m without)";
  EXPECT_LT(with, without + 1e-4);
}

TEST(QuadPlant, MixingFollowsTheCrazyflieLayout) {
  const auto alloc = model::quad_allocation(test::quiet_quad());
  // More thrust on the left rotors (M3, M4) rolls right side down: positive roll torque.
  EXPECT_GT(alloc.wrench(Eigen::Vector4d(0.0, 0.0, 0.1, 0.1))[1], 0.0);
  // More thrust on the front rotors (M1, M4) pitches nose up about -y: negative pitch torque.
  EXPECT_LT(alloc.wrench(Eigen::Vector4d(0.1, 0.0, 0.0, 0.1))[2], 0.0);
  // M1 and M3 turn counter-clockwise, so their drag turns the body clockwise.
  EXPECT_LT(alloc.wrench(Eigen::Vector4d(0.1, 0.0, 0.1, 0.0))[3], 0.0);
  const Eigen::Vector4d w(0.3, 1e-3, -2e-3, 5e-4);
  EXPECT_TRUE(alloc.wrench(alloc.unlimited(w)).isApprox(w, 1e-12));
}

TEST(QuadPlant, ImpulseInFlightAddsToTheVelocities) {
  QuadPlant plant(test::quiet_quad(), Integrator::kRk4, 1);
  RigidState s = at({0.2, -0.1, 1.0});
  s.velocity_mps = {0.1, 0.0, -0.2};
  plant.reset(s);
  plant.apply_impulse({0.5, -0.25, 1.0}, {2.0, 0.0, -1.0});
  const RigidState after = plant.state();
  EXPECT_TRUE(after.position_m.isApprox(s.position_m, 1e-15));
  EXPECT_TRUE(after.velocity_mps.isApprox(Eigen::Vector3d(0.6, -0.25, 0.8), 1e-15));
  EXPECT_TRUE(after.angular_velocity_radps.isApprox(Eigen::Vector3d(2.0, 0.0, -1.0), 1e-15));
  EXPECT_THROW(plant.apply_impulse({NAN, 0.0, 0.0}, Eigen::Vector3d::Zero()), std::invalid_argument);
}

TEST(QuadPlant, ImpulseInContactKeepsTheFootPinned) {
  model::QuadParams p = test::quiet_quad();
  p.noise.ground_sigma_rad = 0.05;  // the touchdown's ground angle must survive the push
  QuadPlant plant(p, Integrator::kRk4, 7);
  QuadPlant twin(p, Integrator::kRk4, 7);
  const double quarter = 0.25 * p.mass_kg * p.gravity_mps2 * 0.9;
  for (QuadPlant* q : {&plant, &twin}) {
    q->reset(at({0.0, 0.0, p.pogo.rest_length_m + 0.002}));
    for (int k = 0; k < 200 && !q->contact().in_contact; ++k) q->step(Eigen::Vector4d::Constant(quarter), 1e-3);
  }
  ASSERT_TRUE(plant.contact().in_contact);
  const Eigen::Vector3d foot = plant.contact().foot_m;
  const double length = plant.contact().spring_length_m;

  // A zero push changes nothing, so the re-derivation is the touchdown's own.
  twin.apply_impulse(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_TRUE(twin.state().velocity_mps.isApprox(plant.state().velocity_mps, 1e-12));

  // A sideways push tips the vehicle about its foot, the way it was pushed.
  plant.apply_impulse({0.05, 0.0, 0.0}, Eigen::Vector3d::Zero());
  EXPECT_TRUE(plant.contact().in_contact);
  EXPECT_EQ(plant.touchdowns(), 1);
  EXPECT_TRUE(plant.contact().foot_m.isApprox(foot, 1e-15));
  EXPECT_DOUBLE_EQ(plant.contact().spring_length_m, length);
  EXPECT_GT(plant.state().angular_velocity_radps.y(), 0.0) << "b3 tips toward +x";
  EXPECT_GT(plant.state().velocity_mps.x(), 0.0);
  EXPECT_LT(plant.state().velocity_mps.x(), 0.05) << "the pinned foot takes part of the push";
  for (int k = 0; k < 5; ++k) plant.step(Eigen::Vector4d::Constant(quarter), 1e-3);
  EXPECT_TRUE(plant.contact().foot_m.isApprox(foot, 1e-15));

  // A push away from the ground cannot be held by a foot that only pushes: it lets go.
  twin.apply_impulse({0.0, 0.0, 2.0}, Eigen::Vector3d::Zero());
  EXPECT_FALSE(twin.contact().in_contact);
  EXPECT_GT(twin.state().velocity_mps.z(), 1.9);
  EXPECT_EQ(twin.touchdowns(), 1);
}

TEST(QuadPlant, RejectsBadInput) {
  QuadPlant plant(test::quiet_quad(), Integrator::kRk4, 1);
  EXPECT_THROW(plant.step(Eigen::Vector4d(0.0, INFINITY, 0.0, 0.0), 1e-3), std::invalid_argument);
  EXPECT_THROW(plant.reset(at({0.0, 0.0, 0.001})), std::invalid_argument);
}

}  // namespace
}  // namespace pogo
