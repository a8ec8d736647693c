// Landings: onto the stand (approach, descent into it, held, motors off), a missed stand going on to the floor, and
// the floor's slow last centimetres.
#include <gtest/gtest.h>

#include "controller_test_support.hpp"
#include "pogo/controller/landing.hpp"

namespace pogo::controller {
namespace {

using test::kMs;
using test::kT0;
using test::state_at;

LandParams with_stand() {
  LandParams p = test::shipped().land;
  p.stand_m = Eigen::Vector3d(0.0, 0.0, 0.1);
  return p;
}

TEST(Landing, GoesToAboveTheStandThenDownIntoItAndIsHeldThere) {
  Landing l(with_stand(), state_at({0.3, 0.0, 0.3}, kT0), {0.3, 0.0, 0.3});
  EXPECT_TRUE(l.onto_stand());
  // The setpoint leaves at speed_mps along the line to 0.1 m above the stand.
  const LandStep first = l.step(state_at({0.3, 0.0, 0.3}, kT0 + 500 * kMs));
  EXPECT_NEAR((first.target_m - Eigen::Vector3d(0.3, 0.0, 0.3)).norm(), 0.1, 1e-9);
  EXPECT_FALSE(first.landed);
  // There (after the path's 0.32 m at 0.2 m/s), and the vehicle over the stand: down at speed_mps, then touch_speed_mps.
  std::int64_t t = kT0 + 1700 * kMs;
  const LandStep above = l.step(state_at({0.0, 0.0, 0.2}, t));
  EXPECT_TRUE(above.target_m.isApprox(Eigen::Vector3d(0.0, 0.0, 0.2)));
  const LandStep lower = l.step(state_at({0.0, 0.0, 0.19}, t + 100 * kMs));
  EXPECT_NEAR(lower.target_m.z(), 0.18, 1e-9);
  const LandStep slow = l.step(state_at({0.0, 0.0, 0.16}, t + 400 * kMs));
  EXPECT_NEAR(slow.target_m.z(), 0.16 - 0.05 * 0.2, 1e-9);
  // Held: at the stand, still, for held_s.
  t += 2 * test::kS;
  EXPECT_FALSE(l.step(state_at({0.0, 0.0, 0.1}, t)).landed);
  EXPECT_FALSE(l.step(state_at({0.0, 0.0, 0.1}, t + 100 * kMs)).landed);
  const LandStep held = l.step(state_at({0.002, 0.0, 0.1}, t + 200 * kMs));
  ASSERT_TRUE(held.landed);
  EXPECT_EQ(*held.landed, "on its stand at (0.000, 0.000, 0.100)");
  EXPECT_LT(held.target_m.z(), 0.1) << "the stand, not the rotors, carries it";
  EXPECT_FALSE(l.take_missed());
}

TEST(Landing, MovingThroughTheStandsPlaceIsNotHeld) {
  Landing l(with_stand(), state_at({0.0, 0.0, 0.2}, kT0), {0.0, 0.0, 0.2});
  l.step(state_at({0.0, 0.0, 0.2}, kT0));
  graph::VehicleState s = state_at({0.0, 0.0, 0.1}, kT0 + test::kS);
  s.velocity_mps = {0.0, 0.0, -0.1};
  for (int i = 0; i < 30; ++i) {
    s.time.stamp_ns += 17 * kMs;
    EXPECT_FALSE(l.step(s).landed);
  }
}

TEST(Landing, AVehicleThatMissesItsStandGoesOnToTheFloorAndSaysSoOnce) {
  Landing l(with_stand(), state_at({0.0, 0.0, 0.2}, kT0), {0.0, 0.0, 0.2});
  l.step(state_at({0.0, 0.0, 0.2}, kT0));
  // The estimated state overshooting the stand by a centimetre as the stand stops the vehicle is no miss.
  EXPECT_FALSE(l.step(state_at({0.002, 0.0, 0.088}, kT0 + 2900 * kMs)).landed);
  EXPECT_TRUE(l.onto_stand()) << "1 cm below the stand: still landing onto it";
  const LandStep missed = l.step(state_at({0.02, 0.0, 0.065}, kT0 + 3 * test::kS));
  EXPECT_FALSE(missed.landed);
  EXPECT_FALSE(l.onto_stand());
  EXPECT_NEAR(missed.target_m.x(), 0.02, 1e-9) << "straight down beside the stand";
  const auto said = l.take_missed();
  ASSERT_TRUE(said);
  EXPECT_NE(said->find("missed its stand at (0.000, 0.000, 0.100): 0.020 m off its centre"), std::string::npos) << *said;
  EXPECT_FALSE(l.take_missed());
  const LandStep down = l.step(state_at({0.02, 0.0, 0.017}, kT0 + 5 * test::kS));
  ASSERT_TRUE(down.landed);
  EXPECT_EQ(*down.landed, "on the floor");
}

TEST(Landing, OntoTheFloorTheLastCentimetresAreSlow) {
  const LandParams p = test::shipped().land;
  Landing l(p, state_at({0.5, 0.5, 0.3}, kT0), {0.1, 0.2, 0.3});
  EXPECT_FALSE(l.onto_stand());
  const LandStep fast = l.step(state_at({0.5, 0.5, 0.28}, kT0 + 100 * kMs));
  EXPECT_TRUE(fast.target_m.isApprox(Eigen::Vector3d(0.1, 0.2, 0.28))) << fast.target_m.transpose();
  // 0.3 to 0.06 m takes 1.2 s; 0.2 s later the setpoint is 0.01 m lower.
  const LandStep slow = l.step(state_at({0.1, 0.2, 0.06}, kT0 + 1400 * kMs));
  EXPECT_NEAR(slow.target_m.z(), 0.05, 1e-9);
  EXPECT_FALSE(slow.landed);
  EXPECT_FALSE(l.step(state_at({0.1, 0.2, 0.018}, kT0 + 2200 * kMs)).landed) << "the foot touches, carrying nothing yet";
  EXPECT_TRUE(l.step(state_at({0.1, 0.2, 0.0174}, kT0 + 2300 * kMs)).landed);
}

TEST(Landing, ParamsAreCheckedNamingTheKey) {
  LandParams p = test::shipped().land;
  p.touch_speed_mps = 0.5;
  try {
    p.validate();
    FAIL() << "a touch faster than the landing was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("land.touch_speed_mps"), std::string::npos) << e.what();
  }
  Params bad = test::shipped();
  bad.stands = {Stand{9, {0.0, 0.0, 0.1}}};
  try {
    bad.validate();
    FAIL() << "a stand of a vehicle not flown here was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("stands[0].vehicle_id 9 is not in vehicles.ids"), std::string::npos) << e.what();
  }
}

TEST(Landing, ATakeOffWithoutAStandIsAcceptedWithTheNoteThatItWillEndOnItsSide) {
  FlightController fc(test::shipped(), test::kVehicle);  // vehicle 7: the shipped stands are vehicle 1's
  fc.on_state(state_at({0.0, 0.0, 0.1}, kT0), kT0);
  const GoalDecision d = fc.on_goal(test::goal_at({0.0, 0.0, 0.3}, graph::GoalMode::kHover, kT0), kT0);
  ASSERT_TRUE(d);
  EXPECT_EQ(d.reason, "vehicle 7 has no stand (stands:): its landing will end on its side");
  Params p = test::shipped();
  p.vehicle_ids = {test::kVehicle};
  p.stands = {Stand{test::kVehicle, {0.0, 0.0, 0.1}}};
  FlightController with(p, test::kVehicle);
  with.on_state(state_at({0.0, 0.0, 0.1}, kT0), kT0);
  EXPECT_EQ(with.on_goal(test::goal_at({0.0, 0.0, 0.3}, graph::GoalMode::kHover, kT0), kT0).reason, "");
}

}  // namespace
}  // namespace pogo::controller
