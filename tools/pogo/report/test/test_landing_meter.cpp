// The landing's outcome: at rest only after kRestS still, upright or on its side, and the final drop's speeds.
#include <gtest/gtest.h>

#include "pogo/report/landing_json.hpp"
#include "pogo/report/landing_meter.hpp"

namespace pogo::report {
namespace {

LandingSample at(double t_s, double z_m, double vz_mps, double body_up = 1.0, double tilt_rate = 0.0, bool off = false) {
  LandingSample s;
  s.t_s = t_s;
  s.r_m = {0.0, 0.0, z_m};
  s.v_mps = {0.0, 0.0, vz_mps};
  s.body_up = body_up;
  s.tilt_rate_radps = tilt_rate;
  s.motors_off = off;
  return s;
}

TEST(LandingMeter, OnAStandTheImpactIsTheArrivalsSpeed) {
  LandingMeter m;
  double t = 0.0;
  for (double z = 0.3; z > 0.16; z -= 0.2 / 60, t += 1.0 / 60) m.add(at(t, z, -0.2));
  for (double z = 0.16; z > 0.1; z -= 0.05 / 60, t += 1.0 / 60) m.add(at(t, z, -0.05));
  EXPECT_FALSE(m.outcome());
  for (int i = 0; i < 12; ++i, t += 1.0 / 60) m.add(at(t, 0.1, 0.0));
  EXPECT_FALSE(m.outcome()) << "motors still on";
  for (int i = 0; i < 12; ++i, t += 1.0 / 60) m.add(at(t, 0.1, 0.0, 1.0, 0.0, true));
  EXPECT_FALSE(m.outcome()) << "not yet still for 0.2 s";
  for (int i = 0; i < 3; ++i, t += 1.0 / 60) m.add(at(t, 0.1, 0.0, 1.0, 0.0, true));
  const auto o = m.outcome();
  ASSERT_TRUE(o);
  EXPECT_TRUE(o->upright());
  EXPECT_NEAR(o->impact_speed_mps, 0.05, 1e-12) << "the 0.2 m/s came above the final 5 cm";
  EXPECT_EQ(o->peak_tilt_rate_radps, 0.0);
  EXPECT_EQ(describe(*o), "upright at z 0.100 m (0.0 deg); the body's impact 0.05 m/s, tilt rate up to 0.0 rad/s");
}

TEST(LandingMeter, OnTheFloorTheFallOntoItsSideCounts) {
  LandingMeter m;
  double t = 0.0;
  for (double z = 0.1; z > 0.018; z -= 0.05 / 60, t += 1.0 / 60) m.add(at(t, z, -0.05));
  m.add(at(t += 1.0 / 60, 0.015, -0.3, 0.7, 12.0, true));
  m.add(at(t += 1.0 / 60, 0.005, -0.6, 0.2, 30.0, true));
  for (int i = 0; i < 20; ++i) m.add(at(t += 1.0 / 60, 0.001, 0.0, 0.03, 0.0, true));
  const auto o = m.outcome();
  ASSERT_TRUE(o);
  EXPECT_FALSE(o->upright());
  EXPECT_NEAR(o->end_tilt_deg, 88.28, 0.01);
  EXPECT_DOUBLE_EQ(o->impact_speed_mps, 0.6);
  EXPECT_DOUBLE_EQ(o->peak_tilt_rate_radps, 30.0);
}

TEST(LandingMeter, MovingAgainRestartsTheRest) {
  LandingMeter m;
  double t = 0.0;
  for (int i = 0; i < 10; ++i) m.add(at(t += 1.0 / 60, 0.1, 0.0, 1.0, 0.0, true));
  m.add(at(t += 1.0 / 60, 0.1, 0.08, 1.0, 0.0, true));
  for (int i = 0; i < 10; ++i) m.add(at(t += 1.0 / 60, 0.1, 0.0, 1.0, 0.0, true));
  EXPECT_FALSE(m.outcome());
}

TEST(LandingJson, RoundTripsAndNullIsNotMeasured) {
  const LandingOutcome o{87.1, 0.001, 18.0, 0.32};
  const nlohmann::json j = landing_json(o);
  EXPECT_EQ(j.at("upright"), false);
  const auto back = landing_from_json(j);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->end_tilt_deg, 87.1);
  EXPECT_EQ(back->end_height_m, 0.001);
  EXPECT_EQ(back->peak_tilt_rate_radps, 18.0);
  EXPECT_EQ(back->impact_speed_mps, 0.32);
  EXPECT_TRUE(landing_json(std::nullopt).is_null());
  EXPECT_FALSE(landing_from_json(nlohmann::json()));
  EXPECT_THROW(landing_from_json(nlohmann::json{{"end_tilt_deg", 1.0}}), nlohmann::json::exception);
}

}  // namespace
}  // namespace pogo::report
