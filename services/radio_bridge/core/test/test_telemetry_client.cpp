// The telemetry client against the emulated Crazyflie's log and param subsystems: the connect sequence, the TOC
// cache, params written at connect, the two blocks and their samples, and the failures a lab would meet.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <unistd.h>

#include "pogo/config/param_file.hpp"
#include "pogo/emulator/crazyflie.hpp"
#include "pogo/emulator/motor_thrust.hpp"
#include "pogo/radio_bridge/telemetry_client.hpp"
#include "pogo/sim/study_params.hpp"

namespace pogo::radio_bridge {
namespace {

constexpr graph::StampNs kMs = 1'000'000;

model::QuadParams airframe() {
  model::QuadParams p = sim::load_quad_study(config::ParamFile::load(std::filesystem::path(POGO_DEPLOY_DIR) / "params" /
                                                                     "crazyflie21_pogo.yaml")).vehicle;
  p.noise = model::NoiseParams{};
  return p;
}

// The vehicle and the client over a perfect link; `drop` loses the client's n-th packet on the way.
struct Bench {
  emulator::Crazyflie cf{airframe(), emulator::AttitudeGains{}, 1};
  TelemetryClient client;
  graph::StampNs now = 0;
  std::size_t sent = 0;
  std::size_t drop_at = 0;  // 0: none
  std::vector<graph::RadioTelemetry> samples;

  explicit Bench(TelemetryParams p) : client(p, 1) {}

  void deliver(const std::vector<crtp::Packet>& to_vehicle) {
    for (const crtp::Packet& p : to_vehicle) {
      if (++sent == drop_at) continue;
      for (const crtp::Packet& back : cf.receive(p, now)) deliver(client.on_packet(back, now));
    }
  }
  void run(double seconds) {
    for (int k = 0; k < static_cast<int>(seconds * 1000); ++k) {
      model::RigidState s;
      s.position_m.z() = 0.5;
      cf.tick(now, s);
      for (const crtp::Packet& d : cf.take_downlink()) deliver(client.on_packet(d, now));
      deliver(client.tick(now));
      while (auto t = client.take_sample()) samples.push_back(*t);
      now += kMs;
    }
  }
};

TelemetryParams params_with(std::string cache_dir = {}) {
  TelemetryParams p;
  p.toc_cache_dir = std::move(cache_dir);
  p.params = {{"powerDist.idleThrust", 1000.0}, {"pm.lowVoltage", 3.3}};
  return p;
}

TEST(TelemetryClient, ConnectsWritesParamsAndStreamsBothBlocks) {
  Bench b(params_with());
  b.deliver(b.client.start(b.now));
  b.run(1.0);
  ASSERT_EQ(b.client.phase(), TelemetryClient::Phase::kStreaming) << b.client.failure();
  EXPECT_EQ(b.cf.params().value("powerDist.idleThrust"), 1000.0) << "written at connect";
  EXPECT_NEAR(b.cf.battery().params().low_voltage_v, 3.3, 1e-6);
  // 100 Hz samples for the second the blocks ran (the first power block opens them).
  EXPECT_GE(b.samples.size(), 95u);
  EXPECT_LE(b.samples.size(), 101u);
  const graph::RadioTelemetry& t = b.samples.back();
  EXPECT_EQ(t.vehicle_id, 1);
  // A full cell with the electronics' idle draw (0.96 W through 0.15 ohm: 35 mV of sag).
  EXPECT_NEAR(t.vbat_v, 4.2 - 0.96 / 4.2 * 0.15, 0.002);
  EXPECT_EQ(t.power_state, graph::PowerState::kBattery);
  EXPECT_EQ(t.battery_level_pct, 90);
  EXPECT_TRUE(t.can_fly);
  EXPECT_FALSE(t.is_flying);
  EXPECT_EQ(t.motor_pwm[0], 0);
  // Consecutive motor blocks 10 ms apart on the vehicle's clock.
  EXPECT_EQ(b.samples[b.samples.size() - 1].log_timestamp_ms - b.samples[b.samples.size() - 2].log_timestamp_ms, 10u);
}

TEST(TelemetryClient, TheMotorsAndTheAttitudeAreTheVehicles) {
  Bench b(params_with());
  b.deliver(b.client.start(b.now));
  b.run(0.2);
  ASSERT_EQ(b.client.phase(), TelemetryClient::Phase::kStreaming) << b.client.failure();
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

TEST(TelemetryClient, ASecondConnectTakesTheTocsFromTheCache) {
  const auto dir = std::filesystem::temp_directory_path() / ("pogo_telemetry_cache_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  {
    Bench first(params_with(dir.string()));
    first.deliver(first.client.start(first.now));
    first.run(0.2);
    ASSERT_EQ(first.client.phase(), TelemetryClient::Phase::kStreaming) << first.client.failure();
    EXPECT_FALSE(first.client.log_toc_from_cache());
    EXPECT_TRUE(std::filesystem::exists(crtp::TocCache(dir).file_for(first.client.log_toc().crc)));
  }
  Bench second(params_with(dir.string()));
  second.deliver(second.client.start(second.now));
  const std::size_t before = second.sent;
  second.run(0.2);
  ASSERT_EQ(second.client.phase(), TelemetryClient::Phase::kStreaming) << second.client.failure();
  EXPECT_TRUE(second.client.log_toc_from_cache());
  EXPECT_TRUE(second.client.param_toc_from_cache());
  // reset + 2 infos + 2 params written + every param read (the TOC's 6) + 4 block commands, no item requests.
  EXPECT_EQ(second.sent, 15u) << "sent " << second.sent << " (" << before << " at start)";
  std::filesystem::remove_all(dir);
}

TEST(TelemetryClient, EveryParamsValueIsReadAtConnect) {
  Bench b(params_with());
  b.deliver(b.client.start(b.now));
  b.run(0.2);
  ASSERT_EQ(b.client.phase(), TelemetryClient::Phase::kStreaming) << b.client.failure();
  EXPECT_TRUE(b.client.take_table_changed());
  EXPECT_FALSE(b.client.take_table_changed()) << "once";
  const crtp::Toc& toc = b.client.param_toc();
  ASSERT_EQ(b.client.param_values().size(), toc.items.size());
  for (const crtp::TocItem& item : toc.items) {
    EXPECT_EQ(b.client.param_values()[item.id], b.cf.params().value(item.full_name())) << item.full_name();
  }
  EXPECT_EQ(b.client.param_values()[toc.find("powerDist.idleThrust")->id], 1000.0) << "as written at connect";
}

TEST(TelemetryClient, ToolsReadAndWriteSingleParamsWhileStreaming) {
  Bench b(params_with());
  const auto refused_early = (b.deliver(b.client.request_param({7, true, "stabilizer.stop", 1.0}, b.now)), b.client.take_param_answers());
  ASSERT_EQ(refused_early.size(), 1u);
  EXPECT_FALSE(refused_early[0].accepted);
  b.deliver(b.client.start(b.now));
  b.run(0.2);
  ASSERT_EQ(b.client.phase(), TelemetryClient::Phase::kStreaming) << b.client.failure();
  (void)b.client.take_table_changed();

  b.deliver(b.client.request_param({1, true, "stabilizer.stop", 1.0}, b.now));
  b.deliver(b.client.request_param({2, false, "powerDist.idleThrust", 0.0}, b.now));
  b.deliver(b.client.request_param({3, true, "firmware.revision0", 5.0}, b.now));      // read-only
  b.deliver(b.client.request_param({4, false, "no.such", 0.0}, b.now));
  b.deliver(b.client.request_param({5, true, "stabilizer.stop", 300.0}, b.now));      // beyond uint8
  b.deliver(b.client.request_param({6, true, "stabilizer.stop", 0.0}, b.now));
  b.run(0.1);
  auto answers = b.client.take_param_answers();
  ASSERT_EQ(answers.size(), 6u);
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
  EXPECT_EQ(b.cf.params().value("stabilizer.stop"), 0.0);
  EXPECT_TRUE(b.client.take_table_changed()) << "the writes changed the table";
  EXPECT_EQ(b.client.param_values()[b.client.param_toc().find("stabilizer.stop")->id], 0.0);
}

TEST(TelemetryClient, AParamRequestWithNoAnswerIsRefusedAndTheLinkGoesOn) {
  Bench b(params_with());
  b.deliver(b.client.start(b.now));
  b.run(0.2);
  ASSERT_EQ(b.client.phase(), TelemetryClient::Phase::kStreaming) << b.client.failure();
  // The vehicle hears nothing from here on (its downlink still flows): every try is lost.
  const std::size_t before = b.sent;
  b.drop_at = b.sent + 1;
  b.deliver(b.client.request_param({9, false, "stabilizer.stop", 0.0}, b.now));
  std::vector<TelemetryClient::ParamAnswer> answers;
  for (int k = 0; k < 40 && answers.empty(); ++k) {
    b.drop_at = b.sent + 1;
    b.run(0.1);
    answers = b.client.take_param_answers();
  }
  ASSERT_EQ(answers.size(), 1u);
  EXPECT_FALSE(answers[0].accepted);
  EXPECT_EQ(answers[0].reason, "no answer from the vehicle after 11 tries");
  EXPECT_EQ(b.sent, before + 11) << "the request and its 10 repeats";
  EXPECT_EQ(b.client.phase(), TelemetryClient::Phase::kStreaming) << "a tool's lost request does not drop the link";
}

TEST(TelemetryClient, ALostRequestIsSentAgain) {
  Bench b(params_with());
  b.drop_at = 3;  // the first log TOC item request
  b.deliver(b.client.start(b.now));
  b.run(1.0);
  EXPECT_EQ(b.client.phase(), TelemetryClient::Phase::kStreaming) << b.client.failure();
  EXPECT_EQ(b.client.resends(), 1u);
}

TEST(TelemetryClient, FailuresCarryTheirReason) {
  TelemetryParams unknown = params_with();
  unknown.params = {{"pm.noSuchThing", 1.0}};
  Bench a(unknown);
  a.deliver(a.client.start(a.now));
  a.run(0.2);
  EXPECT_EQ(a.client.phase(), TelemetryClient::Phase::kFailed);
  EXPECT_NE(a.client.failure().find("no param pm.noSuchThing"), std::string::npos) << a.client.failure();

  TelemetryParams readonly = params_with();
  readonly.params = {{"firmware.revision0", 1.0}};
  Bench r(readonly);
  r.deliver(r.client.start(r.now));
  r.run(0.2);
  EXPECT_NE(r.client.failure().find("read-only"), std::string::npos) << r.client.failure();

  TelemetryParams refused = params_with();
  refused.params = {{"stabilizer.stop", 5.0}};  // the vehicle keeps 0..1
  Bench s(refused);
  s.deliver(s.client.start(s.now));
  s.run(0.2);
  EXPECT_NE(s.client.failure().find("did not take stabilizer.stop"), std::string::npos) << s.client.failure();

  // A silent vehicle: every try times out.
  TelemetryParams quick = params_with();
  quick.max_retries = 2;
  TelemetryClient lone(quick, 1);
  (void)lone.start(0);
  for (graph::StampNs t = 0; t < 2'000 * kMs; t += 10 * kMs) (void)lone.tick(t);
  EXPECT_EQ(lone.phase(), TelemetryClient::Phase::kFailed);
  EXPECT_NE(lone.failure().find("no answer"), std::string::npos) << lone.failure();
}

TEST(TelemetryClient, APowerCycledVehicleIsConnectedAgain) {
  Bench b(params_with());
  b.deliver(b.client.start(b.now));
  b.run(0.5);
  ASSERT_EQ(b.client.phase(), TelemetryClient::Phase::kStreaming);
  b.cf = emulator::Crazyflie(airframe(), emulator::AttitudeGains{}, 1, emulator::BatteryParams{}, b.now);  // its blocks gone
  const std::size_t before = b.samples.size();
  b.run(2.0);
  EXPECT_EQ(b.client.reconnects(), 1u);
  EXPECT_EQ(b.client.phase(), TelemetryClient::Phase::kStreaming) << b.client.failure();
  EXPECT_GT(b.samples.size(), before + 50) << "samples again after the silence";
}

TEST(TelemetryClient, ParamsAreChecked) {
  TelemetryParams p;
  p.motors_period_ms = 20;
  EXPECT_THROW(TelemetryClient(p, 1), std::invalid_argument) << "motors slower than 100 Hz";
  p = TelemetryParams{};
  p.params = {{"nodot", 1.0}};
  EXPECT_THROW(TelemetryClient(p, 1), std::invalid_argument);
}

}  // namespace
}  // namespace pogo::radio_bridge
