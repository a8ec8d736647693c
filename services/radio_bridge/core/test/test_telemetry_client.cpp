// The telemetry client against the emulated Crazyflie's platform, log and param subsystems, serving each shipped
// firmware description: the connect sequence, the TOC cache, params written and read at connect, the two blocks and
// their samples, a vehicle that lacks variables, and the failures a lab would meet, with their back-off.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <filesystem>
#include <random>
#include <utility>
#include <unistd.h>

#include "pogo/config/param_file.hpp"
#include "pogo/emulator/crazyflie.hpp"
#include "pogo/emulator/motor_thrust.hpp"
#include "pogo/radio_bridge/telemetry_client.hpp"
#include "pogo/sim/study_params.hpp"

namespace pogo::radio_bridge {
namespace {

constexpr graph::StampNs kMs = 1'000'000;
using Phase = TelemetryClient::Phase;

model::QuadParams airframe() {
  model::QuadParams p = sim::load_quad_study(config::ParamFile::load(std::filesystem::path(POGO_DEPLOY_DIR) / "params" /
                                                                     "crazyflie21_pogo.yaml")).vehicle;
  p.noise = model::NoiseParams{};
  return p;
}

emulator::FirmwareConfig firmware(const std::string& file, std::int32_t protocol = 7) {
  return {std::make_shared<const emulator::FirmwareDescription>(
              emulator::load_firmware_description(std::filesystem::path(POGO_DEPLOY_DIR) / "firmware" / file)),
          protocol, true};
}

// The vehicle and the client over a perfect link; `drop_at` loses the client's n-th packet on the way, `loss` a share of
// them drawn at random.
struct Bench {
  emulator::Crazyflie cf;
  TelemetryClient client;
  graph::StampNs now = 0;
  std::size_t sent = 0;
  std::size_t drop_at = 0;        // 0: none
  std::size_t drop_reply_at = 0;  // the vehicle takes the n-th packet, its answer is lost; 0: none
  std::function<bool(const crtp::Packet&)> drop_reply_to;  // the first packet to the vehicle it is true for: its answer lost
  std::function<void(crtp::Packet&)> alter_reply;          // changes every answer on its way back
  std::function<bool(const crtp::Packet&)> hold_reply_to;  // the answers to the packets it is true for are held back
  std::vector<crtp::Packet> held_replies;
  double loss = 0.0;
  bool one_ms_link = false;  // packets to the vehicle wait for the next millisecond (else delivered at once)
  std::vector<crtp::Packet> in_flight;
  std::mt19937 rng{3};
  std::vector<graph::RadioTelemetry> samples;

  explicit Bench(TelemetryParams p, const std::string& fw = "crazyflie21.yaml", std::int32_t protocol = 7)
      : cf(airframe(), emulator::AttitudeGains{}, 1, emulator::BatteryParams{}, 0, firmware(fw, protocol)), client(p, 1) {}

  void deliver(const std::vector<crtp::Packet>& to_vehicle) {
    if (one_ms_link) {
      in_flight.insert(in_flight.end(), to_vehicle.begin(), to_vehicle.end());
      return;
    }
    carry(to_vehicle);
  }
  void carry(const std::vector<crtp::Packet>& to_vehicle) {
    for (const crtp::Packet& p : to_vehicle) {
      if (++sent == drop_at) continue;
      if (loss > 0.0 && std::uniform_real_distribution<double>(0.0, 1.0)(rng) < loss) continue;
      auto replies = cf.receive(p, now);
      if (sent == drop_reply_at) continue;
      if (drop_reply_to && drop_reply_to(p)) {
        drop_reply_to = nullptr;
        continue;
      }
      const bool hold = hold_reply_to && hold_reply_to(p);
      for (crtp::Packet& back : replies) {
        if (alter_reply) alter_reply(back);
        if (hold) {
          held_replies.push_back(back);
        } else {
          deliver(client.on_packet(back, now));
        }
      }
    }
  }
  void run(double seconds) {
    for (int k = 0; k < static_cast<int>(seconds * 1000); ++k) {
      model::RigidState s;
      s.position_m.z() = 0.5;
      cf.tick(now, s, Eigen::Vector3d(0.0, 0.0, 9.81));
      carry(std::exchange(in_flight, {}));
      for (const crtp::Packet& d : cf.take_downlink()) deliver(client.on_packet(d, now));
      deliver(client.tick(now));
      while (auto t = client.take_sample()) samples.push_back(*t);
      now += kMs;
    }
  }
  /// Runs until streaming (or failed), at most `seconds`; the time it took.
  double connect(double seconds = 5.0) {
    deliver(client.start(now));
    const graph::StampNs from = now;
    while (client.phase() != Phase::kStreaming && client.phase() != Phase::kFailed && now - from < static_cast<graph::StampNs>(seconds * 1e9)) run(0.001);
    return static_cast<double>(now - from) * 1e-9;
  }
};

TelemetryParams params_with(std::string cache_dir = {}) {
  TelemetryParams p;
  p.toc_cache_dir = std::move(cache_dir);
  p.params = {{"powerDist.idleThrust", 1000.0}, {"pm.lowVoltage", 3.3}};
  p.read_params = {"pm.criticalLowVoltage", "stabilizer.controller"};
  return p;
}

TEST(TelemetryClient, ConnectsWritesParamsAndStreamsBothBlocks) {
  Bench b(params_with());
  b.connect();
  b.run(1.0);
  ASSERT_EQ(b.client.phase(), Phase::kStreaming) << b.client.failure();
  EXPECT_EQ(b.cf.params().value("powerDist.idleThrust"), 1000.0) << "written at connect";
  EXPECT_NEAR(b.cf.battery().params().low_voltage_v, 3.3, 1e-6);
  EXPECT_EQ(b.client.protocol_version(), std::optional<std::int32_t>(7));
  EXPECT_TRUE(b.client.missing().empty()) << b.client.problem();
  // 100 Hz samples for the second the blocks ran.
  EXPECT_GE(b.samples.size(), 95u);
  EXPECT_LE(b.samples.size(), 102u);
  const graph::RadioTelemetry& t = b.samples.back();
  EXPECT_EQ(t.vehicle_id, 1);
  // A full cell with the electronics' idle draw (0.96 W through 0.15 ohm: 35 mV of sag).
  EXPECT_NEAR(t.vbat_v, 4.2 - 0.96 / 4.2 * 0.15, 0.002);
  EXPECT_EQ(t.power_state, graph::PowerState::kBattery);
  EXPECT_EQ(t.battery_level_pct, 90);
  EXPECT_TRUE(t.can_fly);
  EXPECT_FALSE(t.is_flying);
  EXPECT_EQ(t.motor_pwm[0], 0);
  for (bool has : {t.has_vbat, t.has_power_state, t.has_battery_level, t.has_motors, t.has_attitude, t.has_thrust, t.has_acc_z,
                   t.has_sys_flags, t.has_supervisor_info}) {
    EXPECT_TRUE(has);
  }
  EXPECT_EQ(t.acc_z_g, 1.0) << "at rest, exact in a half float";
  EXPECT_TRUE(t.supervisor_info & crtp::supervisor_bit(crtp::SupervisorQuery::kIsArmed));
  // Consecutive motor blocks 10 ms apart on the vehicle's clock.
  EXPECT_EQ(b.samples[b.samples.size() - 1].log_timestamp_ms - b.samples[b.samples.size() - 2].log_timestamp_ms, 10u);
}

TEST(TelemetryClient, TheMotorsAndTheAttitudeAreTheVehicles) {
  Bench b(params_with());
  b.connect();
  ASSERT_EQ(b.client.phase(), Phase::kStreaming) << b.client.failure();
  b.cf.receive(*crtp::encode(crtp::RpytSetpoint{0.0f, 0.0f, 0.0f, 0.0f}), b.now);
  for (int i = 0; i < 5; ++i) {
    b.cf.receive(*crtp::encode(crtp::RpytSetpoint{0.0f, 0.0f, 0.0f, 30000.0f}), b.now);
    b.run(0.1);
  }
  const graph::RadioTelemetry& t = b.samples.back();
  for (int i = 0; i < 4; ++i) EXPECT_EQ(t.motor_pwm[static_cast<std::size_t>(i)], b.cf.motors().pwm[static_cast<std::size_t>(i)]);
  EXPECT_NEAR(t.thrust_pwm, 30000.0, 1.0);
  EXPECT_TRUE(t.is_flying);
  EXPECT_LT(t.vbat_v, 4.2) << "the cell sags under the motors";
}

TEST(TelemetryClient, AVehicleWithoutThePowerManagerStreamsTheRestAndSaysWhatItLacks) {
  Bench b(params_with(), "crazyflie_sitl.yaml");
  b.client = TelemetryClient([] {
    TelemetryParams p;
    p.read_params = {"pm.lowVoltage"};
    return p;
  }(), 1);
  b.connect();
  b.run(0.5);
  ASSERT_EQ(b.client.phase(), Phase::kStreaming) << b.client.failure();
  EXPECT_EQ(b.client.missing(), (std::vector<std::string>{"pm.vbat", "pm.state", "pm.batteryLevel", "pm.lowVoltage"}));
  EXPECT_EQ(b.client.problem(), "the vehicle lacks pm.vbat, pm.state, pm.batteryLevel, pm.lowVoltage: telemetry goes on without them");
  ASSERT_FALSE(b.samples.empty());
  const graph::RadioTelemetry& t = b.samples.back();
  EXPECT_FALSE(t.has_vbat);
  EXPECT_FALSE(t.has_power_state);
  EXPECT_EQ(t.vbat_v, 0.0);
  EXPECT_TRUE(t.has_motors && t.has_attitude && t.has_sys_flags && t.has_supervisor_info);
  EXPECT_GE(b.samples.size(), 45u) << "the motors block still at 100 Hz";
}

TEST(TelemetryClient, WhatIsRequiredFailsTheConnectOnceNamingItAndIsTriedAgainAfterABackOff) {
  TelemetryParams p;
  p.require = {"pm.vbat", "pm.state"};
  Bench b(p, "crazyflie_sitl.yaml");
  const double took = b.connect();
  ASSERT_EQ(b.client.phase(), Phase::kFailed);
  EXPECT_LT(took, 1.0) << "the reason within a second";
  EXPECT_EQ(b.client.failure().rfind("the vehicle has no pm.vbat, pm.state (required: telemetry.require", 0), 0u) << b.client.failure();
  EXPECT_EQ(b.client.connect_failures(), 1u);
  // Tried again after 1 s, then 2 s, then 4 s, then 8 s: not a loop at the radio's pace.
  b.run(8.0);
  EXPECT_EQ(b.client.connect_failures(), 4u);
  EXPECT_EQ(b.client.connect_attempts(), 4u) << "at 0, 1, 3 and 7 s";
  b.run(20.0);
  EXPECT_EQ(b.client.connect_attempts(), 5u) << "at 15 s; the next at 31 s";
  graph::RadioLinkStatus s;
  b.client.describe_connect(s);
  EXPECT_EQ(s.connect_phase, Phase::kFailed);
  EXPECT_EQ(s.connect_problem, b.client.failure());
  EXPECT_EQ(s.protocol_version, 7);
}

TEST(TelemetryClient, ASecondConnectTakesTheTocsFromTheCache) {
  const auto dir = std::filesystem::temp_directory_path() / ("pogo_telemetry_cache_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  {
    Bench first(params_with(dir.string()));
    first.connect();
    ASSERT_EQ(first.client.phase(), Phase::kStreaming) << first.client.failure();
    EXPECT_FALSE(first.client.log_toc_from_cache());
    EXPECT_TRUE(std::filesystem::exists(crtp::TocCache(dir).file_for(first.client.log_toc().crc)));
  }
  Bench second(params_with(dir.string()));
  second.connect();
  ASSERT_EQ(second.client.phase(), Phase::kStreaming) << second.client.failure();
  EXPECT_TRUE(second.client.log_toc_from_cache());
  EXPECT_TRUE(second.client.param_toc_from_cache());
  // link source + version + reset + 2 infos + 2 params written + 2 read + 4 block commands, no item requests.
  EXPECT_EQ(second.sent, 13u);
  std::filesystem::remove_all(dir);
}

TEST(TelemetryClient, OnlyTheConfiguredParamsAreReadAtConnect) {
  Bench b(params_with());
  b.connect();
  ASSERT_EQ(b.client.phase(), Phase::kStreaming) << b.client.failure();
  EXPECT_TRUE(b.client.take_table_changed());
  EXPECT_FALSE(b.client.take_table_changed()) << "once";
  const crtp::Toc& toc = b.client.param_toc();
  ASSERT_EQ(b.client.param_values().size(), toc.items.size());
  std::size_t known = 0;
  for (const crtp::TocItem& item : toc.items) {
    const double v = b.client.param_values()[item.id];
    if (std::isnan(v)) continue;
    ++known;
    EXPECT_EQ(v, b.cf.params().value(item.full_name())) << item.full_name();
  }
  EXPECT_EQ(known, 4u) << "the two written and the two read, of " << toc.items.size();
  EXPECT_EQ(b.client.param_values()[toc.find("powerDist.idleThrust")->id], 1000.0) << "as written at connect";
  EXPECT_EQ(b.client.param_values()[toc.find("stabilizer.controller")->id], 1.0) << "PID, as a booted Crazyflie reads";
}

TEST(TelemetryClient, ToolsReadAndWriteSingleParamsWhileStreaming) {
  Bench b(params_with());
  const auto refused_early = (b.deliver(b.client.request_param({7, true, "stabilizer.stop", 1.0}, b.now)), b.client.take_param_answers());
  ASSERT_EQ(refused_early.size(), 1u);
  EXPECT_FALSE(refused_early[0].accepted);
  b.connect();
  ASSERT_EQ(b.client.phase(), Phase::kStreaming) << b.client.failure();
  (void)b.client.take_table_changed();

  b.deliver(b.client.request_param({1, true, "stabilizer.stop", 1.0}, b.now));
  b.deliver(b.client.request_param({2, false, "powerDist.idleThrust", 0.0}, b.now));
  b.deliver(b.client.request_param({3, true, "firmware.revision0", 5.0}, b.now));      // read-only
  b.deliver(b.client.request_param({4, false, "no.such", 0.0}, b.now));
  b.deliver(b.client.request_param({5, true, "stabilizer.stop", 300.0}, b.now));      // beyond uint8
  b.deliver(b.client.request_param({6, true, "stabilizer.stop", 0.0}, b.now));
  b.deliver(b.client.request_param({8, false, "kalman.pNPos", 0.0}, b.now));           // never read before
  b.run(0.1);
  auto answers = b.client.take_param_answers();
  ASSERT_EQ(answers.size(), 7u);
  std::sort(answers.begin(), answers.end(), [](const auto& x, const auto& y) { return x.request_id < y.request_id; });
  EXPECT_TRUE(answers[0].accepted);
  EXPECT_EQ(answers[0].reason, "stabilizer.stop = 1");
  EXPECT_TRUE(answers[1].accepted);
  EXPECT_EQ(answers[1].reason, "powerDist.idleThrust = 1000");
  EXPECT_FALSE(answers[2].accepted);
  EXPECT_EQ(answers[2].reason, "firmware.revision0 is read-only on the vehicle");
  EXPECT_FALSE(answers[3].accepted);
  EXPECT_EQ(answers[3].reason.rfind("the vehicle has no param no.such", 0), 0u) << answers[3].reason;
  EXPECT_FALSE(answers[4].accepted);
  EXPECT_NE(answers[4].reason.find("stabilizer.stop"), std::string::npos) << answers[4].reason;
  EXPECT_TRUE(answers[5].accepted);
  EXPECT_TRUE(answers[6].accepted);
  EXPECT_EQ(answers[6].reason.rfind("kalman.pNPos = 0", 0), 0u) << answers[6].reason;
  EXPECT_EQ(b.cf.params().value("stabilizer.stop"), 0.0);
  EXPECT_TRUE(b.client.take_table_changed()) << "the writes changed the table";
  EXPECT_EQ(b.client.param_values()[b.client.param_toc().find("stabilizer.stop")->id], 0.0);
}

TEST(TelemetryClient, AParamRequestWithNoAnswerIsRefusedAndTheLinkGoesOn) {
  Bench b(params_with());
  b.connect();
  ASSERT_EQ(b.client.phase(), Phase::kStreaming) << b.client.failure();
  // The vehicle hears nothing from here on (its downlink still flows): every try is lost.
  const std::size_t before = b.sent;
  b.drop_at = b.sent + 1;
  b.deliver(b.client.request_param({9, false, "stabilizer.stop", 0.0}, b.now));
  std::vector<TelemetryClient::ParamAnswer> answers;
  for (int k = 0; k < 4000 && answers.empty(); ++k) {
    b.drop_at = b.sent + 1;
    b.run(0.001);
    answers = b.client.take_param_answers();
  }
  ASSERT_EQ(answers.size(), 1u);
  EXPECT_FALSE(answers[0].accepted);
  EXPECT_EQ(answers[0].reason, "no answer from the vehicle after 11 tries");
  EXPECT_EQ(b.sent, before + 11) << "the request and its 10 repeats";
  EXPECT_EQ(b.client.phase(), Phase::kStreaming) << "a tool's lost request does not drop the link";
}

TEST(TelemetryClient, ALostRequestIsSentAgain) {
  Bench b(params_with());
  b.drop_at = 5;  // the first log TOC item request
  b.connect();
  EXPECT_EQ(b.client.phase(), Phase::kStreaming) << b.client.failure();
  EXPECT_EQ(b.client.resends(), 1u);
}

TEST(TelemetryClient, AVehicleThatDropsAFifthOfItsRequestsStillConnects) {
  Bench b(params_with());
  b.one_ms_link = true;  // a round trip of a millisecond: a lost request is sent again after 20 ms, not 0.2 s
  b.loss = 0.2;
  const double took = b.connect(60.0);
  ASSERT_EQ(b.client.phase(), Phase::kStreaming) << b.client.failure();
  EXPECT_GT(b.client.resends(), 50u);
  EXPECT_EQ(b.client.connect_failures(), 0u);
  EXPECT_LT(took, 0.533 + 0.032 * static_cast<double>(b.client.resends())) << "each loss costs about the shortest timeout (20 ms), not 0.2 s";
}

TEST(TelemetryClient, ABlockMadeByARequestWhoseAnswerWasLostIsNotARefusal) {
  Bench b(params_with());
  // The vehicle takes the motors block's create but its answer is lost: the create sent again finds the block made.
  const auto is_create = [](const crtp::Packet& p) { return p.port == 5 && p.channel == 1 && !p.payload.empty() && p.payload[0] == 6; };
  b.drop_reply_to = is_create;
  int exists = 0;
  b.alter_reply = [&](crtp::Packet& p) {
    const auto r = crtp::decode<crtp::LogControlReply>(p);
    exists += r.ok() && r->error == crtp::errc::kExists;
  };
  b.connect();
  ASSERT_EQ(b.client.phase(), Phase::kStreaming) << b.client.failure();
  EXPECT_EQ(exists, 1) << "the resend was answered EEXIST";
  EXPECT_EQ(b.client.resends(), 1u);
  EXPECT_EQ(b.cf.log().blocks(), 2u);
}

TEST(TelemetryClient, ALateAnswerToAnotherBlocksCommandIsNotThisOnes) {
  // The motors block's create is sent again before its answer comes; both answers come late, the first (done) as the
  // answer, the second (EEXIST, block 1) while the power block's create is outstanding: not that one's refusal.
  Bench b(params_with());
  b.one_ms_link = true;
  b.hold_reply_to = [](const crtp::Packet& p) { return p.port == 5 && p.channel == 1 && p.payload.size() > 1 && p.payload[0] == 6 && p.payload[1] == 1; };
  b.deliver(b.client.start(b.now));
  for (int k = 0; k < 3000 && b.held_replies.size() < 2; ++k) b.run(0.001);
  ASSERT_EQ(b.held_replies.size(), 2u) << "the create and its repeat answered, both held";
  b.hold_reply_to = nullptr;
  const auto held = std::exchange(b.held_replies, {});
  b.deliver(b.client.on_packet(held[0], b.now));  // done: the power block's create goes out
  b.deliver(b.client.on_packet(held[1], b.now));  // the repeat's EEXIST for block 1, late
  b.run(0.1);
  ASSERT_EQ(b.client.phase(), Phase::kStreaming) << b.client.failure();
  EXPECT_EQ(b.cf.log().blocks(), 2u);
  EXPECT_EQ(b.client.connect_failures(), 0u);
}

TEST(TelemetryClient, TheConnectsProgressIsReported) {
  Bench b(params_with());
  b.one_ms_link = true;
  b.deliver(b.client.start(b.now));
  graph::RadioLinkStatus s;
  bool saw_items = false;
  for (int k = 0; k < 2000 && b.client.phase() != Phase::kStreaming; ++k) {
    b.run(0.001);
    b.client.describe_connect(s);
    saw_items = saw_items || (s.connect_phase == Phase::kLogToc && s.toc_items > 300 && s.toc_items_read > 0);
  }
  EXPECT_TRUE(saw_items) << "the log TOC's items as they are read";
  ASSERT_EQ(b.client.phase(), Phase::kStreaming);
  b.client.describe_connect(s);
  EXPECT_EQ(s.connect_phase, Phase::kStreaming);
  EXPECT_EQ(s.connect_attempts, 1u);
  EXPECT_EQ(s.params_read, 2u);
  EXPECT_EQ(s.params_to_read, 2u);
  EXPECT_NEAR(s.connect_s, 0.001 * (2 + 1 + 1 + 339 + 1 + 183 + 2 + 2 + 4), 0.002) << "a request a millisecond";
  EXPECT_EQ(s.connect_problem, "");
}

TEST(TelemetryClient, FailuresCarryTheirReason) {
  TelemetryParams unknown = params_with();
  unknown.params = {{"pm.noSuchThing", 1.0}};
  Bench a(unknown);
  a.connect();
  EXPECT_EQ(a.client.phase(), Phase::kFailed);
  EXPECT_NE(a.client.failure().find("no pm.noSuchThing"), std::string::npos) << a.client.failure();

  TelemetryParams readonly = params_with();
  readonly.params = {{"firmware.revision0", 1.0}};
  Bench r(readonly);
  r.connect();
  EXPECT_NE(r.client.failure().find("read-only"), std::string::npos) << r.client.failure();

  // An answer to a write that is not its echo: refused, not taken.
  Bench d(params_with());
  d.alter_reply = [](crtp::Packet& p) {
    if (p.port == 2 && p.channel == 2 && p.payload.size() > 2) p.payload.back() ^= 0x01;
  };
  d.connect();
  EXPECT_EQ(d.client.phase(), Phase::kFailed);
  EXPECT_NE(d.client.failure().find("did not take powerDist.idleThrust"), std::string::npos) << d.client.failure();

  // A silent vehicle: every try times out.
  TelemetryParams quick = params_with();
  quick.max_retries = 2;
  TelemetryClient lone(quick, 1);
  (void)lone.start(0);
  for (graph::StampNs t = 0; t < 900 * kMs; t += 10 * kMs) (void)lone.tick(t);
  EXPECT_EQ(lone.phase(), Phase::kFailed);
  EXPECT_NE(lone.failure().find("no answer"), std::string::npos) << lone.failure();
  EXPECT_NE(lone.failure().find("platform"), std::string::npos) << lone.failure();
}

TEST(TelemetryClient, APowerCycledVehicleIsConnectedAgain) {
  Bench b(params_with());
  b.connect();
  b.run(0.5);
  ASSERT_EQ(b.client.phase(), Phase::kStreaming);
  b.cf = emulator::Crazyflie(airframe(), emulator::AttitudeGains{}, 1, emulator::BatteryParams{}, b.now, firmware("crazyflie21.yaml"));
  const std::size_t before = b.samples.size();
  b.run(3.0);
  EXPECT_EQ(b.client.reconnects(), 1u);
  EXPECT_EQ(b.client.phase(), Phase::kStreaming) << b.client.failure();
  EXPECT_GT(b.samples.size(), before + 50) << "samples again after the silence";
}

TEST(TelemetryClient, ParamsAreChecked) {
  TelemetryParams p;
  p.motors_period_ms = 20;
  EXPECT_THROW(TelemetryClient(p, 1), std::invalid_argument) << "motors slower than 100 Hz";
  p = TelemetryParams{};
  p.params = {{"nodot", 1.0}};
  EXPECT_THROW(TelemetryClient(p, 1), std::invalid_argument);
  p = TelemetryParams{};
  p.require = {"vbat"};
  EXPECT_THROW(TelemetryClient(p, 1), std::invalid_argument);
}

}  // namespace
}  // namespace pogo::radio_bridge
