// The experiment's pure half: the plan, the power traces, the results on disk (resume), the statistics per height
// and the summary's comparison with the paper.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "pogo/experiment/flight_result.hpp"
#include "pogo/experiment/height_summary.hpp"

namespace pogo::experiment {
namespace {

FlightResult flight(double h, int repeat, double hover_j, double bounce_j, int hard_stops = 0) {
  FlightResult r;
  r.id = {h, repeat};
  r.energy_source = "truth";
  r.window_s = 4.0;
  r.hover_j = hover_j;
  r.bounce_j = bounce_j;
  r.hover_sum_ns = hover_j / 30.0;
  r.bounce_sum_ns = bounce_j / 30.0;
  r.bounces = 5;
  r.hard_stops = hard_stops;
  r.hover_power_w = {9.5, 9.6};
  r.bounce_power_w = {1.0, 12.0};
  r.recording = "flights/" + r.id.name() + ".mcap";
  return r;
}

TEST(Experiment, PlanKeepsAHeightsRepeatsTogether) {
  const auto p = plan({0.3, 0.5}, 2);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0].name(), "h0.30_r1");
  EXPECT_EQ(p[1].name(), "h0.30_r2");
  EXPECT_EQ(p[2].name(), "h0.50_r1");
}

TEST(Experiment, PowerTraceBinsTheJouleMeter) {
  PowerTrace t(10.0, 0.1);
  for (int k = 0; k <= 100; ++k) t.add(10.0 + 0.0167 * k, 9.0 * 0.0167 * k + 100.0);  // 9 W, samples off the bin edges
  const auto w = t.watts();
  ASSERT_GE(w.size(), 15u);
  for (double x : w) EXPECT_NEAR(x, 9.0, 1e-9);
  PowerTrace late(0.0, 0.1);
  late.add(0.35, 0.0);  // the first reading came after the window start: bins from its own
  late.add(0.65, 3.0);
  EXPECT_EQ(late.watts().size(), 3u);
  EXPECT_THROW(PowerTrace(0.0, 0.0), std::invalid_argument);
}

TEST(Experiment, ResultsOnDiskResumeAndRefuseDamage) {
  const auto dir = std::filesystem::temp_directory_path() / ("pogo_experiment_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  EXPECT_FALSE(load(dir, {0.3, 1})) << "not flown yet";
  FlightResult r = flight(0.3, 1, 40.0, 30.0);
  r.battery_start_v = 4.05;
  save(dir, r);
  const auto back = load(dir, {0.3, 1});
  ASSERT_TRUE(back);
  EXPECT_EQ(back->bounce_j, 30.0);
  EXPECT_EQ(back->battery_start_v, 4.05);
  EXPECT_FALSE(back->battery_min_loaded_v);
  EXPECT_EQ(back->bounce_power_w, r.bounce_power_w);
  {
    std::ofstream damaged(result_path(dir, {0.4, 1}));
    damaged << "{\"height_m\": 0.4, \"repe";
  }
  try {
    (void)load(dir, {0.4, 1});
    FAIL() << "a damaged result was taken";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("h0.40_r1.json: not a flight result"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(Experiment, SavingPerHeightWithItsInterval) {
  const std::vector<FlightResult> flights{flight(0.3, 1, 40.0, 26.0), flight(0.3, 2, 42.0, 29.0), flight(0.5, 1, 40.0, 44.0, 2)};
  const auto s = summarize(flights, {0.3, 0.4, 0.5});
  ASSERT_EQ(s.size(), 2u) << "0.4 m was not flown";
  EXPECT_EQ(s[0].flights, 2);
  EXPECT_NEAR(s[0].saving_j.value, 1.0 - 27.5 / 41.0, 1e-12);
  EXPECT_TRUE(std::isfinite(s[0].saving_j.ci95));
  EXPECT_TRUE(std::isnan(s[1].saving_j.ci95)) << "one flight: no interval";
  EXPECT_EQ(s[1].hard_stops, 2);
  EXPECT_EQ(s[1].bottomed_flights, 1);

  FlightResult lab = flight(0.3, 1, 40.0, 30.0, -1);
  EXPECT_EQ(summarize({lab}, {0.3})[0].hard_stops, -1) << "not known without the truth";
}

TEST(Experiment, TheSummarySetsTheMeasuredBesideThePaper) {
  const std::vector<FlightResult> flights{flight(0.3, 1, 40.0, 26.0), flight(0.5, 1, 40.0, 36.0, 3)};
  const std::string md = render_markdown(summarize(flights, {0.3, 0.5}), {"emulator", "the emulator's truth", 1, 4.0, {"h0.50_r2: not flown"}});
  EXPECT_NE(md.find("| 0.30 | 1 | 40.00 | 26.00 | 35.0 % |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 0.3 | the optimal height"), std::string::npos) << md;
  EXPECT_NE(md.find("| a negative saving | 10.0 % | **no** |"), std::string::npos) << md;
  EXPECT_NE(md.find("the best saving of the five, no bottoming out | 35.0 % | yes |"), std::string::npos) << md;
  EXPECT_NE(md.find("Only 2 of the paper's 5 heights"), std::string::npos);
  EXPECT_NE(md.find("- h0.50_r2: not flown"), std::string::npos);
}

}  // namespace
}  // namespace pogo::experiment
