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
  s.writer = {87, "emulator-0123456789abcdef", 4026531840u};
  s.written_ns = 1'766'000'001'000'000'000;
  s.goals[1] = goal(1, graph::GoalMode::kBounce);
  s.goals[7] = goal(7, graph::GoalMode::kEmergencyStop);
  ASSERT_TRUE(save_goals(file, s));
  const auto back = load_goals(file);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->writer, s.writer);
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
  const std::string g = "graph: {domain: 1, graph_id: \"\", netns: 5}\n";
  for (const std::string& text : {std::string(), "goals: [" + g, g + "written_ns: 1\n", g + "written_ns: 1\ngoals:\n  - {vehicle_id: 70000}\n",
                           // an older controller's store: no graph named
                           std::string("written_ns: 1\ngoals: []\n"),
                           g + "written_ns: 1\ngoals:\n  - {vehicle_id: 1, stamp_ns: 2, x_m: .nan, y_m: 0, z_m: 0, yaw_rad: 0, "
                           "mode: hover, request_id: 1, requester: a}\n",
                           g + "written_ns: 1\ngoals:\n  - {vehicle_id: 1, stamp_ns: 2, x_m: 0, y_m: 0, z_m: 0, yaw_rad: 0, "
                           "mode: jump, request_id: 1, requester: a}\n"}) {
    const auto file = dir.path / "bad.yaml";
    std::ofstream(file) << text;
    EXPECT_FALSE(load_goals(file)) << text;
  }
}

TEST(GoalStore, AutoPathIsPerGraph) {
  const config::GraphIdentity a{5, "emulator-00000000000000aa", 4026531840u};
  config::GraphIdentity b = a;
  EXPECT_EQ(goal_store_path("/x/y.yaml", a), std::filesystem::path("/x/y.yaml"));
  EXPECT_EQ(goal_store_path("auto", a).filename(), "controller-goals-domain-5-netns-4026531840-graph-emulator-00000000000000aa.yaml");
  b.domain = 6;
  EXPECT_NE(goal_store_path("auto", a), goal_store_path("auto", b));
  b = a;
  b.graph_id = "emulator-00000000000000ab";  // the next run of the same graph
  EXPECT_NE(goal_store_path("auto", a), goal_store_path("auto", b));
  b = a;
  b.netns = 4026532001u;  // the same graph in another network namespace
  EXPECT_NE(goal_store_path("auto", a), goal_store_path("auto", b));
}

TEST(GoalStore, OtherStoresAreListedWithTheGraphThatWroteThem) {
  test_support::TempDir dir;
  StoredGoals mine, theirs;
  mine.writer = {5, "g-1", 7};
  theirs.writer = {5, "g-2", 7};
  theirs.written_ns = 42;
  theirs.goals[1] = goal(1, graph::GoalMode::kHover);
  const auto own = dir.path / "controller-goals-mine.yaml";
  ASSERT_TRUE(save_goals(own, mine));
  ASSERT_TRUE(save_goals(dir.path / "controller-goals-theirs.yaml", theirs));
  std::ofstream(dir.path / "controller-goals-domain-5.yaml") << "written_ns: 1\ngoals: []\n";  // an older controller's
  std::ofstream(dir.path / "unrelated.yaml") << "x: 1\n";
  const auto others = other_stores(own);
  ASSERT_EQ(others.size(), 2u);
  EXPECT_EQ(others[0].file.filename(), "controller-goals-domain-5.yaml");
  ASSERT_FALSE(others[0].goals);
  EXPECT_NE(others[0].goals.error().message.find("does not name the graph"), std::string::npos);
  ASSERT_TRUE(others[1].goals);
  EXPECT_EQ(others[1].goals->writer, theirs.writer);
  EXPECT_EQ(others[1].goals->written_ns, 42);
  EXPECT_TRUE(other_stores(dir.path / "none" / "controller-goals-x.yaml").empty());
}

}  // namespace
}  // namespace pogo::controller
