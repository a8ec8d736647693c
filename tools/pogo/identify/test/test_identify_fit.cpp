#include <gtest/gtest.h>

#include "pogo/identify/identification.hpp"
#include "pogo/identify/result_files.hpp"
#include "synthetic_bounces.hpp"

namespace pogo::identify {
namespace {

model::QuadParams truth() {
  model::QuadParams q;
  q.thrust_scale = 1.07;
  q.motor_time_constant_s = 0.035;
  q.pogo = {430.0, 1.1, 0.019, 0.005, 0.3};
  return q;
}

model::QuadParams assumed() {
  model::QuadParams q;  // the shipped file's values, where the truth above is away from them
  q.pogo = {394.58, 0.8, 0.01788, 0.004, 0.2};
  return q;
}

double estimate(const Identification& id, Quantity q) { return id.fit.estimates[static_cast<std::size_t>(q)].value; }

TEST(Identify, RecoversThePlantFromItsFlights) {
  test::SyntheticFlight f;
  f.duration_s = 30.0;
  std::vector<FlightSeries> flights{test::fly(truth(), f)};
  // Telemetry as the vehicle would send it: its motors' force, at 100 Hz, the base thrust with it.
  FlightSeries& s = flights.front();
  for (int i = 0; i < 3000; ++i) {
    const double t = i * 0.01 + 0.0003;
    const auto k = std::upper_bound(s.command_t_s.begin(), s.command_t_s.end(), t - f.link_delay_s) - s.command_t_s.begin() - 1;
    if (k < 0) continue;
    s.telemetry_t_s.push_back(t);
    s.motor_sum_n.push_back(s.command_thrust_n[static_cast<std::size_t>(k)]);
    s.base_n.push_back(s.command_thrust_n[static_cast<std::size_t>(k)]);
  }
  const Identification id = identify(flights, assumed());
  SCOPED_TRACE(summary_lines(id) + "rms " + std::to_string(id.fit.rms_m));
  ASSERT_TRUE(id.flights.front().link_delay.has_value());
  EXPECT_NEAR(id.flights.front().link_delay->delay_s, f.link_delay_s, 0.5e-3);
  EXPECT_GT(id.flights.front().bounces, 10);
  const model::QuadParams t = truth();
  // The motors are told by every second of flight: within 2 %. The stick is told only through the one or two poses of
  // each contact, so 30 s give its stiffness and damping to about 15 %: each within its stated interval.
  for (Quantity q : {Quantity::kThrustScale, Quantity::kMotorTimeConstant, Quantity::kSpringK, Quantity::kDamping,
                     Quantity::kRestLength, Quantity::kMinLength, Quantity::kStopRestitution}) {
    const Estimate& e = id.fit.estimates[static_cast<std::size_t>(q)];
    const double want = get(VerticalParams::of(t), q);
    ASSERT_TRUE(e.identifiable) << info(q).key << ": " << e.reason;
    EXPECT_LE(std::abs(e.value - want), e.half_width_95) << info(q).key << " outside its 95 % interval";
    EXPECT_LT(e.half_width_95, 0.2 * want) << info(q).key;
  }
  for (Quantity q : {Quantity::kThrustScale, Quantity::kMotorTimeConstant}) {
    const double want = get(VerticalParams::of(t), q);
    EXPECT_NEAR(estimate(id, q), want, 0.02 * want) << info(q).key;
  }
  const double travel = estimate(id, Quantity::kRestLength) - estimate(id, Quantity::kMinLength);
  EXPECT_NEAR(travel, t.pogo.rest_length_m - t.pogo.min_length_m, 1e-3);
  EXPECT_GT(id.fit.hard_stops, 0);
  EXPECT_LT(id.fit.rms_m, 1e-3);
}

TEST(Identify, WithoutTelemetryTheMotorLagIsNotIdentifiable) {
  test::SyntheticFlight f;
  f.duration_s = 20.0;
  const Identification id = identify({test::fly(truth(), f)}, assumed());
  SCOPED_TRACE(summary_lines(id) + "rms " + std::to_string(id.fit.rms_m));
  EXPECT_FALSE(id.telemetry);
  const Estimate& tau = id.fit.estimates[static_cast<std::size_t>(Quantity::kMotorTimeConstant)];
  EXPECT_FALSE(tau.identifiable);
  EXPECT_NE(tau.reason.find("link"), std::string::npos);
  ASSERT_TRUE(id.lag_with_link_s.has_value());
  EXPECT_NEAR(*id.lag_with_link_s, 0.035 + f.link_delay_s, 0.006);
  const Estimate& k = id.fit.estimates[static_cast<std::size_t>(Quantity::kSpringK)];
  EXPECT_LE(std::abs(k.value - 430.0), k.half_width_95) << "the stick is still told, within its interval";
  EXPECT_NEAR(estimate(id, Quantity::kThrustScale), 1.07, 0.02 * 1.07);
}

}  // namespace
}  // namespace pogo::identify
