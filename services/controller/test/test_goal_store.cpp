#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "../goal_store.hpp"
#include "pogo/test_support/temp_dir.hpp"

namespace pogo::controller {
namespace {

graph::Goal goal(graph::VehicleId id, graph::GoalMode mode) {
  graph::Goal g;
  g.vehicle_id = id;
  g.stamp_ns = 1'766'000'000'123'456'789 + id;
  g.position_m = {0.1 * id, -1.0 / 3.0, 0.3};
  g.yaw_rad = std::nextafter(1.0, 2.0);
  g.mode = mode;
  g.request_id = 0xfedcba9876543210ULL + id;
  g.requester = "pogo goal \"quoted\" (pid 12)";
  return g;
}

TEST(GoalStore, RoundTripsEveryFieldBitForBit) {
  test_support::TempDir dir;
  const auto file = dir.path / "sub" / "goals.yaml";
  StoredGoals s;
  s.written_ns = 1'766'000'001'000'000'000;
  s.goals[1] = goal(1, graph::GoalMode::kBounce);
  s.goals[7] = goal(7, graph::GoalMode::kEmergencyStop);
  ASSERT_TRUE(save_goals(file, s));
  const auto back = load_goals(file);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->written_ns, s.written_ns);
  ASSERT_EQ(back->goals.size(), 2u);
  for (const auto& [id, g] : s.goals) {
    const graph::Goal& r = back->goals.at(id);
    EXPECT_EQ(r.stamp_ns, g.stamp_ns);
    EXPECT_EQ(r.position_m, g.position_m);
    EXPECT_EQ(r.yaw_rad, g.yaw_rad);
    EXPECT_EQ(r.mode, g.mode);
    EXPECT_EQ(r.request_id, g.request_id);
    EXPECT_EQ(r.requester, g.requester);
    EXPECT_EQ(r.origin, graph::GoalOrigin::kRestored);
  }
}

TEST(GoalStore, MissingOrDamagedFilesAreErrors) {
  test_support::TempDir dir;
  EXPECT_FALSE(load_goals(dir.path / "none.yaml"));
  for (const char* text : {"", "goals: [", "written_ns: 1\n", "written_ns: 1\ngoals:\n  - {vehicle_id: 70000}\n",
                           "written_ns: 1\ngoals:\n  - {vehicle_id: 1, stamp_ns: 2, x_m: .nan, y_m: 0, z_m: 0, yaw_rad: 0, "
                           "mode: hover, request_id: 1, requester: a}\n",
                           "written_ns: 1\ngoals:\n  - {vehicle_id: 1, stamp_ns: 2, x_m: 0, y_m: 0, z_m: 0, yaw_rad: 0, "
                           "mode: jump, request_id: 1, requester: a}\n"}) {
    const auto file = dir.path / "bad.yaml";
    std::ofstream(file) << text;
    EXPECT_FALSE(load_goals(file)) << text;
  }
}

TEST(GoalStore, AutoPathIsPerDomain) {
  EXPECT_EQ(goal_store_path("/x/y.yaml", 3), std::filesystem::path("/x/y.yaml"));
  EXPECT_NE(goal_store_path("auto", 0), goal_store_path("auto", 1));
  EXPECT_EQ(goal_store_path("auto", 5).filename(), "controller-goals-domain-5.yaml");
}

}  // namespace
}  // namespace pogo::controller
