#include <chrono>
#include <iostream>
#include <memory>
#include <thread>

#include "commands.hpp"
#include "pogo/dds/endpoints.hpp"
#include "pogo/dds/graph_clock.hpp"
#include "pogo/dds/topics.hpp"
#include "pogo/msg/EmulatorControlPubSubTypes.h"

namespace pogo::cli {
namespace {

struct EmulatorArgs {
  std::string action;
  int vehicle = 1;
  std::vector<double> dv{0.0, 0.0, 0.0};
  std::vector<double> dw{0.0, 0.0, 0.0};
  int domain = 0;
  double wait_s = 3.0;
};

}  // namespace

Runner add_emulator_command(CLI::App& app) {
  auto a = std::make_shared<EmulatorArgs>();
  CLI::App* sub = app.add_subcommand("emulator", "Control the plant emulator: reset, push, freeze/drop/resume the mocap");
  sub->add_option("action", a->action, "reset, push, freeze-mocap, drop-mocap or resume-mocap")
      ->required()
      ->check(CLI::IsMember({"reset", "push", "freeze-mocap", "drop-mocap", "resume-mocap"}));
  sub->add_option("--vehicle", a->vehicle, "vehicle id")->check(CLI::Range(0, 65535))->capture_default_str();
  sub->add_option("--dv", a->dv, "push: velocity change [m/s], world x y z")->expected(3);
  sub->add_option("--dw", a->dw, "push: angular-rate change [rad/s], body x y z")->expected(3);
  sub->add_option("--domain", a->domain, "DDS domain id")->check(CLI::Range(0, 232));
  sub->add_option("--wait", a->wait_s, "seconds to wait for the emulator to be discovered")->check(CLI::NonNegativeNumber)->capture_default_str();
  return [a] {
    msg::EmulatorControl c;
    c.vehicle_id(static_cast<std::uint16_t>(a->vehicle));
    c.stamp_ns(dds::graph_now_ns());
    c.action(a->action == "reset"          ? msg::EMULATOR_RESET
             : a->action == "push"         ? msg::EMULATOR_PUSH
             : a->action == "freeze-mocap" ? msg::EMULATOR_FREEZE_MOCAP
             : a->action == "drop-mocap"   ? msg::EMULATOR_DROP_MOCAP
                                           : msg::EMULATOR_RESUME_MOCAP);
    for (int i = 0; i < 3; ++i) {
      c.delta_v_mps()[static_cast<std::size_t>(i)] = a->dv[static_cast<std::size_t>(i)];
      c.delta_w_radps()[static_cast<std::size_t>(i)] = a->dw[static_cast<std::size_t>(i)];
    }
    dds::DdsConfig cfg;
    cfg.domain_id = a->domain;
    dds::Participant participant(cfg);
    dds::Writer<msg::EmulatorControlPubSubType> writer(participant, std::string(dds::kEmulatorControlTopic.name),
                                                       std::string(dds::kEmulatorControlTopic.profile));
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(a->wait_s);
    while (writer.matched() == 0 && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (writer.matched() == 0) {
      std::cerr << "pogo: error: no emulator is running\n";
      return 1;
    }
    writer.write(c);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    std::cout << "emulator: " << a->action << " vehicle " << a->vehicle << "\n";
    return 0;
  };
}

}  // namespace pogo::cli
