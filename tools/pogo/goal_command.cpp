#include <chrono>
#include <iostream>
#include <memory>
#include <thread>

#include "commands.hpp"
#include "pogo/dds/endpoints.hpp"
#include "pogo/dds/graph_clock.hpp"
#include "pogo/dds/topics.hpp"
#include "pogo/msg/GoalPubSubTypes.h"
#include "pogo/service/convert.hpp"

namespace pogo::cli {
namespace {

struct GoalArgs {
  int vehicle = 1;
  std::string mode = "hover";
  double x = 0.0, y = 0.0, z = 0.3, yaw = 0.0;
  double wait_s = 3.0;
  int domain = 0;
};

}  // namespace

Runner add_goal_command(CLI::App& app) {
  auto a = std::make_shared<GoalArgs>();
  CLI::App* sub = app.add_subcommand("goal", "Send a goal and mode to a vehicle (pogo/goal, latched)");
  sub->add_option("--vehicle", a->vehicle, "vehicle id")->check(CLI::Range(0, 65535))->capture_default_str();
  sub->add_option("--mode", a->mode, "hover, bounce, land or estop")->check(CLI::IsMember({"hover", "bounce", "land", "estop"}))->capture_default_str();
  sub->add_option("--x", a->x, "goal x [m]")->capture_default_str();
  sub->add_option("--y", a->y, "goal y [m]")->capture_default_str();
  sub->add_option("--z", a->z, "goal height [m]")->capture_default_str();
  sub->add_option("--yaw", a->yaw, "goal heading [rad]")->capture_default_str();
  sub->add_option("--wait", a->wait_s, "seconds to wait for a controller to take it")->check(CLI::NonNegativeNumber)->capture_default_str();
  sub->add_option("--domain", a->domain, "DDS domain id")->check(CLI::Range(0, 232));
  return [a] {
    graph::Goal g;
    g.vehicle_id = static_cast<graph::VehicleId>(a->vehicle);
    g.stamp_ns = dds::graph_now_ns();
    g.position_m = Eigen::Vector3d(a->x, a->y, a->z);
    g.yaw_rad = a->yaw;
    g.mode = a->mode == "bounce" ? graph::GoalMode::kBounce
           : a->mode == "land"   ? graph::GoalMode::kLand
           : a->mode == "estop"  ? graph::GoalMode::kEmergencyStop
                                 : graph::GoalMode::kHover;
    if (!g.position_m.allFinite() || !std::isfinite(g.yaw_rad)) throw std::invalid_argument("the goal must be finite");
    dds::DdsConfig cfg;
    cfg.domain_id = a->domain;
    dds::Participant participant(cfg);
    dds::Writer<msg::GoalPubSubType> writer(participant, std::string(dds::kGoalTopic.name), std::string(dds::kGoalTopic.profile));
    writer.write(service::to_msg(g));
    // Transient local: the goal stays available while this writer lives, so wait for a reader.
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(a->wait_s);
    while (writer.matched() == 0 && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (writer.matched() == 0) {
      std::cerr << "pogo: error: no controller took the goal within " << a->wait_s << " s\n";
      return 1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // let the reliable protocol deliver it
    std::cout << "goal: vehicle " << a->vehicle << " " << a->mode << " at (" << a->x << ", " << a->y << ", " << a->z << ")\n";
    return 0;
  };
}

}  // namespace pogo::cli
