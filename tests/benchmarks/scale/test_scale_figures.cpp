// The benchmark of scale's arithmetic on a made-up trace: the last command of each frame, rates and losses per vehicle,
// CPU per process with the tool left out of the graph's.
#include <gtest/gtest.h>

#include "scale_figures.hpp"

namespace pogo::bench {
namespace {

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kT0 = 1'700'000'000'000'000'000;

service::HopStamps row(std::uint32_t frame, graph::VehicleId v, std::int64_t sent_after_ms,
                       graph::CommandKind kind = graph::CommandKind::kFly) {
  const std::int64_t at = kT0 + frame * 16'666'667;
  return {frame, at, at + kMs / 4, at + kMs / 2, at + 3 * kMs / 4, at + sent_after_ms * kMs, kind, v};
}

TEST(ScaleFigures, LastOfFrameRatesAndLosses) {
  std::vector<service::HopStamps> rows;
  for (std::uint32_t frame = 0; frame < 60; ++frame) {
    rows.push_back(row(frame, 1, 1));
    if (frame != 30) rows.push_back(row(frame, 2, 3));  // vehicle 2 loses frame 30: the frame's last is then vehicle 1's
  }
  rows.push_back(row(61, 3, 9, graph::CommandKind::kStop));  // not a fly command: left out
  ScaleInput in;
  in.vehicles = 2;
  in.from_ns = kT0;
  in.to_ns = kT0 + 1'000'000'000;
  in.cpu = {{"pogo-estimator", 1.0, 1.25}, {"pogo-controller", 2.0, 2.5}, {"pogo-mission", 0.0, 0.4}};
  in.tool = "pogo-mission";
  in.flown = 2;
  const ScaleFigures f = scale_figures(in, rows);
  EXPECT_EQ(f.vehicles_commanded, 2);
  EXPECT_EQ(f.lost_commands, 1u);
  EXPECT_DOUBLE_EQ(f.min_rate_hz, 59.0);
  EXPECT_DOUBLE_EQ(f.median_rate_hz, 60.0);
  EXPECT_EQ(f.last_of_frame.samples, 60u);
  EXPECT_EQ(f.last_of_frame.p50_us, 3000);
  EXPECT_EQ(f.end_to_end.samples, 119u);
  EXPECT_EQ(f.pose_hop.p50_us, 250);
  EXPECT_DOUBLE_EQ(f.graph_cpu_percent, 75.0);  // 25 % + 50 %, not the tool's 40 %
  EXPECT_DOUBLE_EQ(f.cpu_percent.at("pogo-mission"), 40.0);
  const ScaleFigures back = scale_figures_from_json(nlohmann::json::parse(to_json(f).dump()));
  EXPECT_EQ(to_json(back), to_json(f));
  EXPECT_NE(format_scale_table({f}).find("       2   2/2         75%"), std::string::npos) << format_scale_table({f});
}

}  // namespace
}  // namespace pogo::bench
