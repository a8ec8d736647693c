// pogo-emulator: N emulated Crazyflie 2.1 PogoDrones at 1 kHz, paced to real time, speaking the
// hardware's protocols: NatNet (as Motive) to the mocap bridge over UDP unicast, CRTP over UDP (one port
// per vehicle) from the radio bridge. Ground truth goes out on pogo/emulator/frame and pogo/emulator/truth at the mocap rate;
// pogo/emulator/control resets, pushes and injects faults.
//
// The trigger here is the 1 ms clock of the simulation; a CRTP datagram wakes it early. NatNet requests
// (connects, keep-alives) are answered within 10 ms.
#include <poll.h>

#include <chrono>
#include <cmath>
#include <thread>
#include <optional>
#include <vector>

#include "pogo/dds/frame_topics.hpp"
#include "pogo/dds/graph_clock.hpp"
#include "pogo/dds/topics.hpp"
#include "pogo/dds/trigger.hpp"
#include "pogo/emulator/emulator_params.hpp"
#include "pogo/emulator/mocap.hpp"
#include "pogo/emulator/vehicle_sim.hpp"
#include "pogo/msg/convert.hpp"
#include "pogo/natnet/server.hpp"
#include "pogo/protocols/sockets.hpp"
#include "pogo/service/replies.hpp"
#include "pogo/service/service.hpp"
#include "pogo/graph/emulator_actions.hpp"
#include "pogo/graph/service_names.hpp"

namespace {

namespace dds = pogo::dds;
namespace emu = pogo::emulator;

constexpr std::int64_t kNatNetPollPeriodNs = 10'000'000;


struct Vehicle {
  emu::VehicleSim sim;
  pogo::proto::UdpSocket crtp;
  std::optional<pogo::proto::UdpSocket> client;  ///< the port cflib's UDP scan looks at (firmware.client_base_port)
  std::optional<pogo::proto::Endpoint> host;  ///< where its last packet came from: where log data goes
  pogo::proto::UdpSocket* host_socket = nullptr;  ///< and on which of its sockets
};

pogo::service::Answer apply(const pogo::msg::EmulatorControl& c, std::vector<Vehicle>& vehicles, emu::MocapEmulator& mocap) {
  for (auto& v : vehicles) {
    if (v.sim.id() != c.vehicle_id()) continue;
    switch (c.action()) {
      case pogo::msg::EMULATOR_RESET:
        if (std::string why = v.sim.reset_refusal(); !why.empty()) return {false, "reset refused: " + why};
        v.sim.reset();
        break;
      case pogo::msg::EMULATOR_PUSH: {
        const Eigen::Vector3d dv(c.delta_v_mps()[0], c.delta_v_mps()[1], c.delta_v_mps()[2]);
        const Eigen::Vector3d dw(c.delta_w_radps()[0], c.delta_w_radps()[1], c.delta_w_radps()[2]);
        if (!dv.allFinite() || !dw.allFinite()) return {false, "push: the velocity changes must be finite"};
        v.sim.push(dv, dw);
        break;
      }
      case pogo::msg::EMULATOR_FREEZE_MOCAP: mocap.set_fault(v.sim.id(), emu::MocapFault::kFreeze); break;
      case pogo::msg::EMULATOR_DROP_MOCAP: mocap.set_fault(v.sim.id(), emu::MocapFault::kUntracked); break;
      case pogo::msg::EMULATOR_RESUME_MOCAP: mocap.set_fault(v.sim.id(), emu::MocapFault::kNone); break;
      default: return {false, "unknown action " + std::to_string(static_cast<int>(c.action()))};
    }
    return {true, {}};
  }
  std::string ids;
  for (const auto& v : vehicles) ids += (ids.empty() ? "" : ", ") + std::to_string(v.sim.id());
  return {false, "vehicle " + std::to_string(c.vehicle_id()) + " is not emulated (vehicles: " + ids + ")"};
}

/// `natnet`: the emulated Motive's address and ports; `crtp_address`: the address the emulated radios bind (the
/// command line).
int run(pogo::service::ServiceContext& ctx, const pogo::natnet::ServerConfig& natnet, const std::string& crtp_address) {
  const std::filesystem::path file(ctx.params.name());
  const emu::EmulatorParams params = emu::read_emulator_params(ctx.params.node(), ctx.params.name(), file.parent_path());
  const emu::PlantSetup plant = emu::load_plant(params);
  const auto start_ns = dds::graph_now_ns();

  std::vector<Vehicle> vehicles;
  std::vector<pogo::graph::VehicleId> ids;
  for (std::size_t i = 0; i < params.vehicles.size(); ++i) {
    const auto& slot = params.vehicles[i];
    auto socket = pogo::proto::UdpSocket::bind(crtp_address, slot.crtp_port);
    if (!socket) throw std::runtime_error("CRTP port " + std::to_string(slot.crtp_port) + ": " + socket.error().message);
    std::optional<pogo::proto::UdpSocket> client;
    if (slot.client_port != 0) {
      auto c = pogo::proto::UdpSocket::bind(crtp_address, slot.client_port);
      if (!c) throw std::runtime_error("firmware.client_base_port: port " + std::to_string(slot.client_port) + ": " + c.error().message);
      client = std::move(*c);
    }
    emu::VehicleSim sim(emu::vehicle_config(params, i, plant), plant.vehicle, start_ns);
    emu::VehicleFaults faults;
    faults.receive_loss = params.receive_loss;
    sim.set_faults(faults);
    vehicles.push_back(Vehicle{std::move(sim), std::move(*socket), std::move(client), std::nullopt, nullptr});
    ids.push_back(slot.id);
    ctx.log->info("vehicle {} ({}): CRTP on udp://{}:{}{}", slot.id, slot.rigid_body_name, crtp_address, slot.crtp_port,
                  slot.client_port != 0 ? " and udp://" + crtp_address + ":" + std::to_string(slot.client_port) + " (cflib's scan)" : "");
  }
  ctx.log->info("firmware: {} (protocol {}, {}), log TOC {} variables, param TOC {} params{}", params.firmware_file.filename().string(),
                params.firmware.protocol_version, params.firmware.auto_arm ? "arms itself" : "armed by its client",
                params.firmware.description->log.size(), params.firmware.description->params.size(),
                params.receive_loss > 0.0 ? "; losing " + std::to_string(std::lround(100.0 * params.receive_loss)) + " % of received datagrams" : "");
  emu::MocapEmulator mocap(params.mocap, ids, start_ns);
  pogo::natnet::ServerConfig ncfg = natnet;
  ncfg.high_res_clock_frequency_hz = params.mocap.clock_hz;
  auto server = pogo::natnet::Server::open(ncfg);
  if (!server) throw std::runtime_error("NatNet server: " + server.error().message);
  server->set_model_def(emu::model_def(params));
  ctx.log->info("NatNet server on {}:{}", ncfg.bind_address, server->command_port());

  dds::FramedWriter<pogo::msg::EmulatorTruthPubSubType> truth(ctx.participant, dds::kTruthTopic);
  dds::Reader<pogo::msg::EmulatorControlPubSubType> control(ctx.participant, dds::kEmulatorControlTopic);
  pogo::service::Replier replies(ctx.participant, ctx.name, ctx.log);
  pogo::service::require_instances(vehicles.size(), truth.max_instances(), "vehicles");
  // Each vehicle's sockets: its CRTP port, then its client port if it has one.
  std::vector<pollfd> fds;
  std::vector<std::pair<std::size_t, pogo::proto::UdpSocket*>> fd_owner;
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    fds.push_back(pollfd{vehicles[i].crtp.fd(), POLLIN, 0});
    fd_owner.emplace_back(i, &vehicles[i].crtp);
    if (vehicles[i].client) {
      fds.push_back(pollfd{vehicles[i].client->fd(), POLLIN, 0});
      fd_owner.emplace_back(i, &*vehicles[i].client);
    }
  }

  std::vector<emu::VehicleTruth> truths(vehicles.size());
  std::int64_t last_natnet_poll_ns = 0;
  while (!dds::Shutdown::requested()) {
    const auto now = dds::graph_now_ns();
    const double now_s = static_cast<double>(now) * 1e-9;
    // Only after the wait said so: a poll per socket and step would be most of the host's system calls.
    for (std::size_t k = 0; k < fds.size(); ++k) {
      if ((fds[k].revents & POLLIN) == 0) continue;
      auto& [i, socket] = fd_owner[k];
      auto& v = vehicles[i];
      for (auto d = socket->receive(0); d; d = socket->receive(0)) {
        ++ctx.status.samples_in;
        const auto packet = pogo::crtp::parse(d->bytes);
        if (!packet) {
          ++ctx.status.rejected;
          continue;
        }
        v.host = d->from;
        v.host_socket = socket;
        for (const auto& reply : v.sim.receive(*packet, now)) {
          if (const auto bytes = pogo::crtp::serialize(reply); bytes) (void)socket->send_to(*bytes, d->from);
        }
      }
    }
    for (auto& v : vehicles) {
      v.sim.advance_to(now);
      for (const auto& data : v.sim.take_downlink()) {
        if (!v.host) break;  // nobody has connected: like a radio no one listens to
        if (const auto bytes = pogo::crtp::serialize(data); bytes) (void)v.host_socket->send_to(*bytes, *v.host);
      }
    }
    for (std::size_t i = 0; i < vehicles.size(); ++i) truths[i] = vehicles[i].sim.truth();
    mocap.capture(now, truths);
    for (const auto& frame : mocap.frames_due(now)) {
      if (auto s = server->publish(frame, now_s); !s) ctx.status.error("NatNet: " + s.error().message);
      ++ctx.status.samples_out;
      // The frame first (the flying tools' input), then one per vehicle (the recorder's, the other tools').
      pogo::graph::TruthFrame f;
      f.source = ctx.instance;
      f.stamp_ns = now;
      for (const auto& t : truths) f.truths.push_back(emu::truth_sample(t));
      auto m = pogo::msg::to_msg(f);
      (void)truth.write(m);  // refusals are counted: write_failures below
    }
    if (now - last_natnet_poll_ns >= kNatNetPollPeriodNs) {
      if (auto polled = server->poll(now_s, 0); !polled) ctx.status.error("NatNet: " + polled.error().message);
      last_natnet_poll_ns = now;
    }
    for (const auto& c : control.take_all()) {
      const pogo::service::Request r{c.request_id(), c.vehicle_id(), c.requester().to_string(),
                                           pogo::graph::emulator_action_name(static_cast<pogo::graph::EmulatorAction>(c.action()))};
      if (!replies.answer(r, now, [&] { return apply(c, vehicles, mocap); }).accepted) ++ctx.status.rejected;
    }
    ctx.status.write_failures = truth.failures() + replies.failures();
    ctx.clock.take(now, ctx.status);
    ctx.status.maybe_publish(now);
    // Sleep to the next millisecond of the simulation, waking early for a CRTP packet.
    const auto next = vehicles.empty() ? now + 1'000'000 : vehicles.front().sim.now_ns() + emu::VehicleSim::kStepNs;
    const std::int64_t wait_ns = std::max<std::int64_t>(0, next - dds::graph_now_ns());
    const timespec ts{static_cast<time_t>(wait_ns / 1'000'000'000), static_cast<long>(wait_ns % 1'000'000'000)};
    for (auto& f : fds) f.revents = 0;
    ::ppoll(fds.data(), fds.size(), &ts, nullptr);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  pogo::natnet::ServerConfig natnet;
  natnet.bind_address = "127.0.0.1";
  std::string crtp_address = "127.0.0.1";
  return pogo::service::service_main(
      argc, argv,
      {std::string(pogo::graph::kEmulatorService), "PogoDrone plant emulator: NatNet out, CRTP in, ground truth on DDS", "emulator_params.yaml",
       [&](CLI::App& app) {
         app.add_option("--natnet-address", natnet.bind_address, "address the emulated Motive binds")->capture_default_str();
         app.add_option("--crtp-address", crtp_address,
                        "address the emulated vehicles' radios bind (a radio bridge on another host sends there)")
             ->capture_default_str();
         app.add_option("--natnet-port", natnet.command_port, "NatNet command port")->check(CLI::Range(0, 65535))->capture_default_str();
         app.add_option("--natnet-data-port", natnet.data_port, "NatNet data port (frames' source)")
             ->check(CLI::Range(0, 65535))
             ->capture_default_str();
       },
       [&](pogo::service::ServiceContext& ctx) { return run(ctx, natnet, crtp_address); }});
}
