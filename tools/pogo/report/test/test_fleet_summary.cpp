// The fleet's table: a row per vehicle, failures with their reason, and a fleet line over the vehicles that flew.
#include <gtest/gtest.h>

#include "pogo/report/fleet_summary.hpp"

namespace pogo::report {
namespace {

FlightSummary flown(double bounce_sum, double rms_m, double p50, double p99) {
  FlightSummary s;
  s.bounces = 5;
  s.energy.bounce_time_s = 5.0;
  s.energy.hover_rate_sum_n = 0.3;  // hover for the same time: 1.5 N s
  s.energy.bounce_sum_ns = bounce_sum;
  s.energy.hover_power_w = 10.0;
  s.energy.bounce_j = 25.0;
  s.hover_rms_error_m = rms_m;
  s.latency = {100, p50, p99, p99};
  s.battery_end_v = 3.91;
  return s;
}

TEST(FleetSummary, RowsAndTheFleetLine) {
  const std::string text = format_fleet_summary({{1, flown(0.9, 0.0011, 700, 2100), ""},
                                                 {2, std::nullopt, "no sample of vehicle 2 within the timeout"},
                                                 {3, flown(0.6, 0.0020, 900, 3100), ""}});
  EXPECT_NE(text.find("       1        5      40.0%      50.0%       1.1 mm        700       2100     3.91 V  flown\n"), std::string::npos) << text;
  EXPECT_NE(text.find("       2        -          -"), std::string::npos) << text;
  EXPECT_NE(text.find("no sample of vehicle 2 within the timeout"), std::string::npos);
  EXPECT_NE(text.find("fleet: 2 of 3 vehicles flew the mission; saving eq. 7 50.0 % (40.0 .. 60.0), rotor power 50.0 % (50.0 .. 50.0); "
                      "hover RMS worst 2.0 mm; latency p50 700 .. 900 us, worst p99 3100 us\n"),
            std::string::npos)
      << text;
}

TEST(FleetSummary, NoVehicleFlew) {
  EXPECT_NE(format_fleet_summary({{4, std::nullopt, "interrupted"}}).find("fleet: 0 of 1 vehicles flew the mission\n"), std::string::npos);
}

}  // namespace
}  // namespace pogo::report
