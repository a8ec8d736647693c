// pogo-controller: per vehicle, the Bounce-Hover Controller over the geometric position controller.
// Trigger: pogo/state (one command per state); the goal is read as the latest value; the watchdog
// timeout makes the core stand in with its safe action when states stop coming.
#include <map>

#include "pogo/dds/graph_clock.hpp"
#include "pogo/dds/topics.hpp"
#include "pogo/dds/trigger.hpp"
#include "pogo/flight_control/flight_controller.hpp"
#include "pogo/flight_control/params.hpp"
#include "pogo/msg/ControlCommandPubSubTypes.h"
#include "pogo/msg/GoalPubSubTypes.h"
#include "pogo/msg/VehicleStatePubSubTypes.h"
#include "pogo/service/convert.hpp"
#include "pogo/service/service.hpp"
#include "pogo/graph/service_names.hpp"

namespace {

namespace dds = pogo::dds;
namespace fc = pogo::flight_control;
using pogo::graph::VehicleId;

constexpr double kWatchdogS = 0.01;

int run(pogo::service::ServiceContext& ctx) {
  const fc::Params params = fc::load_params(ctx.params);
  dds::Reader<pogo::msg::VehicleStatePubSubType> states(ctx.participant, std::string(dds::kStateTopic.name),
                                                        std::string(dds::kStateTopic.profile));
  dds::Reader<pogo::msg::GoalPubSubType> goals(ctx.participant, std::string(dds::kGoalTopic.name),
                                               std::string(dds::kGoalTopic.profile));
  dds::Writer<pogo::msg::ControlCommandPubSubType> commands(ctx.participant, std::string(dds::kCommandTopic.name),
                                                            std::string(dds::kCommandTopic.profile));
  std::map<VehicleId, fc::FlightController> controllers;
  const auto controller = [&](VehicleId id) -> fc::FlightController& {
    auto it = controllers.find(id);
    if (it == controllers.end()) {
      it = controllers.emplace(id, fc::FlightController(params, id)).first;
      ctx.log->info("vehicle {}: controller started", id);
    }
    return it->second;
  };
  const auto publish = [&](const std::optional<pogo::graph::Command>& c) {
    if (c && commands.write(pogo::service::to_msg(*c))) ++ctx.status.samples_out;
  };

  dds::Trigger trigger;
  trigger.attach(states.data_condition());
  while (trigger.wait(kWatchdogS) != dds::Trigger::Wake::kShutdown) {
    const auto now = dds::graph_now_ns();
    for (const auto& m : goals.take_all()) {
      const auto g = pogo::service::from_msg(m);
      if (!g || !controller(g->vehicle_id).on_goal(*g)) {
        ++ctx.status.rejected;
        ctx.log->warn("goal for vehicle {} refused", m.vehicle_id());
        continue;
      }
      ctx.log->info("vehicle {}: goal ({:.2f}, {:.2f}, {:.2f}) mode {}", g->vehicle_id, g->position_m.x(), g->position_m.y(),
                    g->position_m.z(), static_cast<int>(g->mode));
    }
    for (const auto& m : states.take_all()) {
      ++ctx.status.samples_in;
      const auto s = pogo::service::from_msg(m);
      if (!s) {
        ++ctx.status.rejected;
        continue;
      }
      publish(controller(s->vehicle_id).on_state(*s, now));
    }
    for (auto& [id, c] : controllers) publish(c.tick(now));
    ctx.status.deadline_misses = states.deadline_misses();
    ctx.status.maybe_publish(now);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return pogo::service::service_main(
      argc, argv, {std::string(pogo::graph::kControllerService), "Bounce-Hover Controller: pogo/state + pogo/goal to pogo/command", "controller.yaml", {}, run});
}
