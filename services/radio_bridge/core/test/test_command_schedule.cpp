// A wake's commands in the order the links carry them.
#include <gtest/gtest.h>

#include <map>

#include "pogo/radio_bridge/command_schedule.hpp"

namespace pogo::radio_bridge {
namespace {

using graph::CommandKind;

const WriterId kController{1};
const WriterId kIntruder{2};

PendingCommand command(graph::VehicleId v, CommandKind kind, std::int64_t stamp_ns, const WriterId& writer = kController) {
  PendingCommand p;
  p.command.vehicle_id = v;
  p.command.kind = kind;
  p.command.time.stamp_ns = stamp_ns;
  p.writer = writer;
  return p;
}

std::vector<std::pair<int, std::int64_t>> order_of(const CommandSchedule& s) {
  std::vector<std::pair<int, std::int64_t>> out;
  for (const auto& p : s.order) out.emplace_back(p.command.vehicle_id, p.command.time.stamp_ns);
  return out;
}

const auto kNeverSent = [](graph::VehicleId) { return std::optional<graph::StampNs>{}; };

TEST(CommandSchedule, ThreeFramesWaitingSendEachVehiclesNewestOnce) {
  std::vector<PendingCommand> wake;
  for (std::int64_t frame = 1; frame <= 3; ++frame) {
    for (graph::VehicleId v = 1; v <= 4; ++v) wake.push_back(command(v, CommandKind::kFly, frame));
  }
  const auto s = schedule_commands(wake, kNeverSent);
  EXPECT_EQ(order_of(s), (std::vector<std::pair<int, std::int64_t>>{{1, 3}, {2, 3}, {3, 3}, {4, 3}}));
  EXPECT_EQ(s.superseded, 8u);
}

TEST(CommandSchedule, StopsFirstThenSafeLevelsThenTheLongestWaiting) {
  std::map<graph::VehicleId, graph::StampNs> last{{1, 500}, {2, 100}, {3, 300}, {4, 900}, {5, 50}};
  const auto s = schedule_commands({command(1, CommandKind::kFly, 10), command(2, CommandKind::kFly, 10), command(3, CommandKind::kFly, 10),
                                    command(4, CommandKind::kStop, 10), command(5, CommandKind::kSafeLevel, 10)},
                                   [&](graph::VehicleId v) { return std::optional<graph::StampNs>{last.at(v)}; });
  EXPECT_EQ(order_of(s), (std::vector<std::pair<int, std::int64_t>>{{4, 10}, {5, 10}, {2, 10}, {3, 10}, {1, 10}}));
  EXPECT_EQ(s.superseded, 0u);
}

TEST(CommandSchedule, AnEmergencyStopIsNeverSupersededAndGoesOutBeforeTheNewer) {
  const auto s = schedule_commands({command(1, CommandKind::kFly, 1), command(1, CommandKind::kEmergencyStop, 2),
                                    command(1, CommandKind::kFly, 3), command(2, CommandKind::kStop, 1), command(2, CommandKind::kFly, 2)},
                                   kNeverSent);
  ASSERT_EQ(s.order.size(), 3u);
  EXPECT_EQ(s.order[0].command.kind, CommandKind::kEmergencyStop);
  EXPECT_EQ(s.order[1].command.time.stamp_ns, 3);
  EXPECT_EQ(s.order[2].command.vehicle_id, 2);
  EXPECT_EQ(s.order[2].command.kind, CommandKind::kFly) << "a stop superseded by the controller's newer decision";
  EXPECT_EQ(s.superseded, 2u);
}

TEST(CommandSchedule, AnotherControllersCommandsSupersedeNothing) {
  // The intruder's newer command must not push out the owner's: it is refused later, and the vehicle would get nothing.
  const auto s = schedule_commands({command(1, CommandKind::kFly, 1, kController), command(1, CommandKind::kFly, 2, kIntruder)}, kNeverSent);
  ASSERT_EQ(s.order.size(), 2u);
  EXPECT_EQ(s.order[0].writer, kController);
  EXPECT_EQ(s.order[1].writer, kIntruder);
  EXPECT_EQ(s.superseded, 0u);
}

}  // namespace
}  // namespace pogo::radio_bridge
