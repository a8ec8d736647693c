#include "pogo/radio_bridge/command_schedule.hpp"

#include <algorithm>
#include <map>
#include <tuple>

namespace pogo::radio_bridge {
namespace {

using graph::CommandKind;

int urgency(CommandKind k) {
  switch (k) {
    case CommandKind::kEmergencyStop:
    case CommandKind::kStop: return 2;
    case CommandKind::kSafeLevel: return 1;
    case CommandKind::kFly: return 0;
  }
  return 2;  // an unknown kind is refused by the core; sent early, it costs no vehicle its turn
}

}  // namespace

CommandSchedule schedule_commands(const std::vector<PendingCommand>& wake,
                                  const std::function<std::optional<graph::StampNs>(graph::VehicleId)>& last_sent_ns) {
  CommandSchedule out;
  // Per vehicle and controller: the indices kept (the emergency stops, then the newest command).
  std::map<std::pair<graph::VehicleId, WriterId>, std::vector<std::size_t>> kept;
  for (std::size_t i = 0; i < wake.size(); ++i) {
    auto& k = kept[{wake[i].command.vehicle_id, wake[i].writer}];
    if (!k.empty() && wake[k.back()].command.kind != CommandKind::kEmergencyStop) {
      k.pop_back();
      ++out.superseded;
    }
    k.push_back(i);
  }
  struct Group {
    int urgency = 0;
    std::optional<graph::StampNs> last_sent;
    graph::VehicleId vehicle = 0;
    std::vector<std::size_t> indices;
  };
  std::map<graph::VehicleId, Group> by_vehicle;
  for (const auto& [key, indices] : kept) {
    Group& g = by_vehicle[key.first];
    g.vehicle = key.first;
    for (const auto i : indices) {
      g.urgency = std::max(g.urgency, urgency(wake[i].command.kind));
      g.indices.push_back(i);
    }
  }
  std::vector<Group> groups;
  groups.reserve(by_vehicle.size());
  for (auto& [id, g] : by_vehicle) {
    g.last_sent = last_sent_ns(id);
    std::sort(g.indices.begin(), g.indices.end());  // arrival order within a vehicle, whichever controller
    groups.push_back(std::move(g));
  }
  // Never sent sorts first (nullopt < any stamp).
  std::stable_sort(groups.begin(), groups.end(), [](const Group& a, const Group& b) {
    return std::tie(b.urgency, a.last_sent, a.vehicle) < std::tie(a.urgency, b.last_sent, b.vehicle);
  });
  for (const auto& g : groups) {
    for (const auto i : g.indices) out.order.push_back(wake[i]);
  }
  return out;
}

}  // namespace pogo::radio_bridge
