// The emulated Crazyflie's log, param and memory subsystems as a cflib-style client meets them: the version handshake,
// the TOCs, log blocks and their data, params that act on the vehicle and persist, the memories, and the battery.
#include <gtest/gtest.h>

#include "emulator_test_support.hpp"
#include "pogo/emulator/crazyflie.hpp"

namespace pogo::emulator {
namespace {

using test::kMs;
using test::kS;
using test::packet;
using test::resting;
using test::rpyt;

struct Client {
  model::QuadParams vehicle = test::airframe();
  Crazyflie cf;
  StampNs now = 0;

  explicit Client(const std::string& firmware = "crazyflie21.yaml", BatteryParams battery = {}, NonVolatile kept = {})
      : cf(vehicle, AttitudeGains{}, 1, battery, 0, test::firmware(7, true, firmware), std::move(kept)) {}

  template <class Reply, class Request>
  Reply ask(const Request& request) {
    const auto replies = cf.receive(packet(request), now);
    EXPECT_EQ(replies.size(), 1u) << "one answer";
    if (replies.size() != 1) return Reply{};
    const auto down = crtp::decode_downlink(replies[0]);
    EXPECT_TRUE(down.ok() && std::holds_alternative<Reply>(*down));
    return down.ok() && std::holds_alternative<Reply>(*down) ? std::get<Reply>(*down) : Reply{};
  }
  std::size_t replies_to(const crtp::Uplink& request) {
    return cf.receive(*crtp::encode_uplink(request), now).size();
  }
  void run(double seconds, const model::RigidState& truth = resting()) {
    for (int k = 0; k < static_cast<int>(seconds * 1000); ++k) {
      cf.tick(now, truth, test::at_rest());
      now += kMs;
    }
  }
  std::vector<crtp::LogData> data() {
    std::vector<crtp::LogData> out;
    for (const crtp::Packet& p : cf.take_downlink()) {
      const auto d = crtp::decode<crtp::LogData>(p);
      EXPECT_TRUE(d.ok());
      if (d) out.push_back(*d);
    }
    return out;
  }
  crtp::Toc param_toc() {
    const auto info = ask<crtp::ParamTocInfo>(crtp::ParamTocInfoRequest{});
    crtp::Toc toc{crtp::TocKind::kParam, info.crc, {}};
    for (std::uint16_t id = 0; id < info.count; ++id) toc.items.push_back(*ask<crtp::ParamTocItem>(crtp::ParamTocItemRequest{id}).item);
    return toc;
  }
  crtp::Toc log_toc() {
    crtp::Toc toc;
    const auto info = ask<crtp::LogTocInfo>(crtp::LogTocInfoRequest{});
    toc.crc = info.crc;
    for (std::uint16_t id = 0; id < info.count; ++id) {
      const auto item = ask<crtp::LogTocItem>(crtp::LogTocItemRequest{id});
      EXPECT_TRUE(item.item.has_value());
      if (item.item) toc.items.push_back(*item.item);
    }
    return toc;
  }
};

TEST(OnboardTelemetry, AnswersCflibsVersionHandshake) {
  Client c;
  EXPECT_EQ(c.ask<crtp::LinkSourceReply>(crtp::LinkSourceRequest{}).text, "Bitcraze Crazyflie");
  EXPECT_GE(c.ask<crtp::ProtocolVersionReply>(crtp::ProtocolVersionRequest{}).version, crtp::kTocV2ProtocolVersion);
  EXPECT_FALSE(c.ask<crtp::DeviceTypeReply>(crtp::DeviceTypeRequest{}).text.empty());
}

TEST(OnboardTelemetry, ServesTheFirmwaresLogVariablesByName) {
  Client c;
  const crtp::Toc toc = c.log_toc();
  ASSERT_TRUE(crtp::check_toc(toc).ok());
  for (const char* name : {"pm.vbat", "pm.state", "pm.batteryLevel", "motor.m1", "motor.m4", "stabilizer.roll",
                           "stabilizer.pitch", "stabilizer.yaw", "stabilizer.thrust", "sys.isFlying"}) {
    EXPECT_NE(toc.find(name), nullptr) << name;
  }
  EXPECT_EQ(toc.find("pm.vbat")->type, static_cast<std::uint8_t>(crtp::VarType::kFloat));
  EXPECT_EQ(toc.find("pm.state")->type, static_cast<std::uint8_t>(crtp::VarType::kInt8));
  EXPECT_EQ(toc.find("motor.m1")->type, static_cast<std::uint8_t>(crtp::VarType::kUint16)) << "uint16_t in the firmware";
  EXPECT_EQ(toc.items.size(), 337u - 6u + 8u) << "the SITL build's, less the UKF's six, plus the power manager's eight";
  EXPECT_FALSE(c.ask<crtp::LogTocItem>(crtp::LogTocItemRequest{static_cast<std::uint16_t>(toc.items.size())}).item)
      << "beyond the TOC";
  EXPECT_EQ(c.ask<crtp::LogTocInfo>(crtp::LogTocInfoRequest{}).crc, Client{}.ask<crtp::LogTocInfo>(crtp::LogTocInfoRequest{}).crc)
      << "the same firmware, the same CRC: a client's cache holds";
  EXPECT_NE(c.ask<crtp::LogTocInfo>(crtp::LogTocInfoRequest{}).crc, Client{"crazyflie_sitl.yaml"}.ask<crtp::LogTocInfo>(crtp::LogTocInfoRequest{}).crc);
  Client sitl{"crazyflie_sitl.yaml"};
  const crtp::Toc sitl_toc = sitl.log_toc();
  EXPECT_EQ(sitl_toc.items.size(), 337u) << "as the CrazySim build announced";
  EXPECT_EQ(sitl_toc.find("pm.vbat"), nullptr);
  EXPECT_EQ(sitl.param_toc().items.size(), 205u);
}

TEST(OnboardTelemetry, SimulatedVariablesReadTheVehicleAndTheRestZero) {
  Client c;
  const crtp::Toc toc = c.log_toc();
  std::vector<crtp::LogVariable> vars;
  for (const char* name : {"stateEstimate.z", "acc.z", "supervisor.info", "kalman.stateX"}) {
    const crtp::TocItem* item = toc.find(name);
    ASSERT_NE(item, nullptr) << name;
    vars.push_back(crtp::LogVariable{crtp::VarType::kFloat, 0, item->id});
  }
  vars[2].fetch_as = crtp::VarType::kUint16;
  ASSERT_EQ(c.ask<crtp::LogControlReply>(crtp::LogCreateBlock{3, vars}).error, crtp::errc::kOk);
  ASSERT_EQ(c.ask<crtp::LogControlReply>(crtp::LogStartBlockV2{3, 10}).error, crtp::errc::kOk);
  c.run(0.05, resting(0.42));
  const auto data = c.data();
  ASSERT_FALSE(data.empty());
  const std::vector<crtp::VarType> types{crtp::VarType::kFloat, crtp::VarType::kFloat, crtp::VarType::kUint16, crtp::VarType::kFloat};
  const auto v = crtp::unpack_log_values(types, data.back().values);
  ASSERT_TRUE(v.ok());
  EXPECT_NEAR((*v)[0], 0.42, 1e-6) << "the height";
  EXPECT_NEAR((*v)[1], 1.0, 1e-3) << "one g at rest";
  EXPECT_TRUE(static_cast<std::uint16_t>((*v)[2]) & crtp::supervisor_bit(crtp::SupervisorQuery::kIsArmed));
  EXPECT_EQ((*v)[3], 0.0) << "the Kalman filter does not run here";
}

TEST(OnboardTelemetry, ABlockIsSentEveryPeriodWithItsTimestamp) {
  Client c;
  const crtp::Toc toc = c.log_toc();
  const auto vbat = toc.find("pm.vbat")->id;
  const auto m1 = toc.find("motor.m1")->id;
  const auto reply = c.ask<crtp::LogControlReply>(crtp::LogCreateBlock{
      1, {crtp::LogVariable{crtp::VarType::kFloat, 0, vbat}, crtp::LogVariable{crtp::VarType::kUint16, 3, m1}}});
  EXPECT_EQ(reply.error, crtp::errc::kOk);
  EXPECT_EQ(c.ask<crtp::LogControlReply>(crtp::LogStartBlock{1, 10}).error, crtp::errc::kOk);  // 100 ms
  c.cf.receive(rpyt(0.0f, 0.0f, 0.0f, 0.0f), c.now);
  c.cf.receive(rpyt(0.0f, 0.0f, 0.0f, 30000.0f), c.now);
  c.run(1.0);
  const auto data = c.data();
  ASSERT_EQ(data.size(), 10u) << "0, 100, ..., 900 ms";
  for (std::size_t i = 0; i < data.size(); ++i) {
    EXPECT_EQ(data[i].block, 1);
    EXPECT_EQ(data[i].timestamp_ms, 100 * i);
    const auto values = crtp::unpack_log_values(std::vector<crtp::VarType>{crtp::VarType::kFloat, crtp::VarType::kUint16}, data[i].values);
    ASSERT_TRUE(values.ok()) << values.error().message;
    EXPECT_GT((*values)[0], 3.5) << "vbat under load";
    EXPECT_LT((*values)[0], 4.2);
    if (i > 0) {
      EXPECT_NEAR((*values)[1], 30000.0, 3000.0) << "motor 1 at about the commanded PWM";
    }
  }
  EXPECT_EQ(c.ask<crtp::LogControlReply>(crtp::LogStopBlock{1}).error, crtp::errc::kOk);
  c.run(0.5);
  EXPECT_TRUE(c.data().empty()) << "stopped";
}

TEST(OnboardTelemetry, BlockErrorsAreTheFirmwares) {
  Client c;
  const crtp::LogVariable f{crtp::VarType::kFloat, 0, 0};
  EXPECT_EQ(c.ask<crtp::LogControlReply>(crtp::LogCreateBlock{1, {f}}).error, crtp::errc::kOk);
  EXPECT_EQ(c.ask<crtp::LogControlReply>(crtp::LogCreateBlock{1, {f}}).error, crtp::errc::kExists);
  EXPECT_EQ(c.ask<crtp::LogControlReply>(crtp::LogAppendBlock{1, {crtp::LogVariable{crtp::VarType::kFloat, 0, 999}}}).error,
            crtp::errc::kNoEntry);
  EXPECT_EQ(c.ask<crtp::LogControlReply>(crtp::LogAppendBlock{1, {f, f, f, f, f, f}}).error, crtp::errc::kTooBig)
      << "7 floats are 28 bytes";
  EXPECT_EQ(c.ask<crtp::LogControlReply>(crtp::LogAppendBlock{2, {f}}).error, crtp::errc::kNoEntry);
  EXPECT_EQ(c.ask<crtp::LogControlReply>(crtp::LogStartBlock{9, 10}).error, crtp::errc::kNoEntry);
  for (std::uint8_t b = 2; b <= 16; ++b) EXPECT_EQ(c.ask<crtp::LogControlReply>(crtp::LogCreateBlock{b, {f}}).error, crtp::errc::kOk);
  EXPECT_EQ(c.ask<crtp::LogControlReply>(crtp::LogCreateBlock{17, {f}}).error, crtp::errc::kNoMemory) << "16 blocks";
  EXPECT_EQ(c.ask<crtp::LogControlReply>(crtp::LogDeleteBlock{5}).error, crtp::errc::kOk);
  EXPECT_EQ(c.ask<crtp::LogControlReply>(crtp::LogDeleteBlock{5}).error, crtp::errc::kNoEntry);
  EXPECT_EQ(c.ask<crtp::LogControlReply>(crtp::LogReset{}).error, crtp::errc::kOk);
  EXPECT_EQ(c.cf.log().blocks(), 0u);
}

TEST(OnboardTelemetry, ParamsActOnTheVehicle) {
  Client c;
  const crtp::Toc toc = c.param_toc();
  ASSERT_TRUE(crtp::check_toc(toc).ok());
  const auto stop = toc.find("stabilizer.stop")->id;
  EXPECT_EQ(c.ask<crtp::ParamReadReply>(crtp::ParamReadRequest{stop}).value, (std::vector<std::uint8_t>{0}));
  c.run(0.01);
  c.cf.receive(rpyt(0.0f, 0.0f, 0.0f, 0.0f), c.now);
  c.cf.receive(rpyt(0.0f, 0.0f, 0.0f, 30000.0f), c.now);
  c.run(0.01);
  EXPECT_GT(c.cf.motors().force_n.sum(), 0.0);
  const auto echo = c.ask<crtp::ParamWriteReply>(crtp::ParamWriteRequest{stop, {7}});
  EXPECT_TRUE(crtp::write_accepted(crtp::ParamWriteRequest{stop, {7}}, echo)) << "any value, as the firmware takes it";
  c.run(0.01);
  EXPECT_EQ(c.cf.motors().force_n.sum(), 0.0) << "stabilizer.stop cuts the motors";
  // A float the firmware would hold as NaN is held as NaN, and read back as it was written.
  const auto low_id = toc.find("pm.lowVoltage")->id;
  const std::vector<std::uint8_t> nan_bytes{0x00, 0x00, 0xC0, 0x7F};
  EXPECT_TRUE(crtp::write_accepted(crtp::ParamWriteRequest{low_id, nan_bytes}, c.ask<crtp::ParamWriteReply>(crtp::ParamWriteRequest{low_id, nan_bytes})));
  EXPECT_EQ(c.ask<crtp::ParamReadReply>(crtp::ParamReadRequest{low_id}).value, nan_bytes);
  c.run(0.2);
  // Read-only: no answer, as the firmware.
  EXPECT_EQ(c.replies_to(crtp::ParamWriteRequest{toc.find("firmware.revision0")->id, {1, 0, 0, 0}}), 0u);
  // Set by name, with the type checked.
  const auto low = *crtp::encode_var(crtp::VarType::kFloat, 3.5, "pm.lowVoltage");
  EXPECT_EQ(c.ask<crtp::ParamSetByNameReply>(crtp::ParamSetByName{"pm", "lowVoltage", crtp::param_type::kFloat32, low}).error,
            crtp::errc::kOk);
  EXPECT_DOUBLE_EQ(c.cf.battery().params().low_voltage_v, 3.5);
  EXPECT_EQ(c.ask<crtp::ParamSetByNameReply>(crtp::ParamSetByName{"pm", "lowVoltage", crtp::param_type::kUint8, {1}}).error,
            crtp::errc::kInvalid);
  EXPECT_EQ(c.ask<crtp::ParamSetByNameReply>(crtp::ParamSetByName{"pm", "nothing", crtp::param_type::kUint8, {1}}).error,
            crtp::errc::kNoEntry);
  EXPECT_EQ(c.ask<crtp::ParamReadReply>(crtp::ParamReadRequest{999}).status, crtp::errc::kNoEntry);
}

TEST(OnboardTelemetry, TheTypeBytesCarryTheFlagsAndPersistentParamsAnswerTheirExtendedType) {
  Client c;
  const crtp::Toc toc = c.param_toc();
  EXPECT_EQ(toc.find("pm.lowVoltage")->type, 0x36) << "float, core, extended (persistent)";
  EXPECT_EQ(toc.find("powerDist.idleThrust")->type, 0x3A);
  EXPECT_EQ(toc.find("stabilizer.stop")->type, 0x28) << "uint8, core";
  EXPECT_EQ(toc.find("system.selftestPassed")->type, 0x60) << "int8, core, read-only";
  const auto low = toc.find("pm.lowVoltage")->id;
  const auto stop = toc.find("stabilizer.stop")->id;
  EXPECT_EQ(c.ask<crtp::ParamMiscReply<crtp::kParamGetExtendedType>>(crtp::ParamGetExtendedType{low}).bytes,
            (std::vector<std::uint8_t>{crtp::kParamExtendedPersistent}));
  EXPECT_EQ(c.ask<crtp::ParamMiscReply<crtp::kParamGetExtendedType>>(crtp::ParamGetExtendedType{stop}).bytes,
            (std::vector<std::uint8_t>{crtp::errc::kNoEntry}));
  std::size_t persistent = 0;
  for (const auto& item : toc.items) persistent += (item.type & crtp::param_type::kExtended) != 0;
  EXPECT_GT(persistent, 90u) << "the PID and Mellinger gains, the power manager's thresholds, ...";
}

TEST(OnboardTelemetry, AStoredParamSurvivesAPowerCycle) {
  Client c;
  const crtp::Toc toc = c.param_toc();
  const auto idle = toc.find("powerDist.idleThrust")->id;
  const std::vector<std::uint8_t> v{0x10, 0x27, 0, 0};  // 10000
  ASSERT_TRUE(crtp::write_accepted(crtp::ParamWriteRequest{idle, v}, c.ask<crtp::ParamWriteReply>(crtp::ParamWriteRequest{idle, v})));
  EXPECT_EQ(c.ask<crtp::ParamMiscReply<crtp::kParamPersistentGetState>>(crtp::ParamPersistentGetState{idle}).bytes,
            (std::vector<std::uint8_t>{0, 0, 0, 0, 0})) << "not stored: the state, then the default";
  EXPECT_EQ(c.ask<crtp::ParamMiscReply<crtp::kParamPersistentStore>>(crtp::ParamPersistentStore{idle}).bytes,
            (std::vector<std::uint8_t>{crtp::errc::kOk}));
  EXPECT_EQ(c.ask<crtp::ParamMiscReply<crtp::kParamPersistentGetState>>(crtp::ParamPersistentGetState{idle}).bytes,
            (std::vector<std::uint8_t>{1, 0, 0, 0, 0, 0x10, 0x27, 0, 0})) << "stored: the default, then the stored value";
  Client rebooted{"crazyflie21.yaml", {}, c.cf.non_volatile()};
  EXPECT_EQ(rebooted.ask<crtp::ParamReadReply>(crtp::ParamReadRequest{idle}).value, v);
  EXPECT_EQ(rebooted.ask<crtp::ParamMiscReply<crtp::kParamPersistentClear>>(crtp::ParamPersistentClear{idle}).bytes,
            (std::vector<std::uint8_t>{crtp::errc::kOk}));
  EXPECT_EQ(rebooted.ask<crtp::ParamMiscReply<crtp::kParamPersistentClear>>(crtp::ParamPersistentClear{idle}).bytes,
            (std::vector<std::uint8_t>{crtp::errc::kNoEntry}));
  EXPECT_EQ(rebooted.ask<crtp::ParamMiscReply<crtp::kParamGetDefaultValue>>(crtp::ParamGetDefaultValue{idle}).bytes,
            (std::vector<std::uint8_t>{0, 0, 0, 0}));
  Client again{"crazyflie21.yaml", {}, rebooted.cf.non_volatile()};
  EXPECT_EQ(again.ask<crtp::ParamReadReply>(crtp::ParamReadRequest{idle}).value, (std::vector<std::uint8_t>{0, 0, 0, 0}));
}

TEST(OnboardTelemetry, TheMemoriesOfABareCrazyflie21) {
  Client c;
  EXPECT_EQ(c.ask<crtp::MemCountReply>(crtp::MemCountRequest{}).count, 4);
  const std::vector<std::pair<std::uint8_t, std::uint32_t>> expected{
      {crtp::mem_type::kEeprom, 8191}, {crtp::mem_type::kTrajectory, 4096}, {crtp::mem_type::kTester, 4096},
      {crtp::mem_type::kDeckMemory, 0x50000000}};
  for (std::uint8_t id = 0; id < 4; ++id) {
    const auto d = c.ask<crtp::MemDetailsReply>(crtp::MemDetailsRequest{id});
    ASSERT_TRUE(d.details.has_value());
    EXPECT_EQ(d.details->type, expected[id].first);
    EXPECT_EQ(d.details->size, expected[id].second);
  }
  EXPECT_FALSE(c.ask<crtp::MemDetailsReply>(crtp::MemDetailsRequest{4}).details.has_value()) << "the firmware's [2, id]";
  // The configuration block as cflib reads it: 16 bytes, then 5.
  auto head = c.ask<crtp::MemReadReply>(crtp::MemReadRequest{0, 0, 16});
  const auto tail = c.ask<crtp::MemReadReply>(crtp::MemReadRequest{0, 16, 5});
  ASSERT_EQ(head.status, 0);
  head.data.insert(head.data.end(), tail.data.begin(), tail.data.end());
  const auto block = crtp::decode_config_block(head.data);
  ASSERT_TRUE(block.ok()) << block.error().message;
  EXPECT_EQ(*block, crtp::ConfigBlock{}) << "channel 80, 2M, E7E7E7E7E7";
  EXPECT_EQ(c.ask<crtp::MemReadReply>(crtp::MemReadRequest{0, 8180, 20}).status, crtp::kMemStatusIo) << "past the end";
  // Written as cflib writes it (one packet), it takes effect at the next boot.
  crtp::ConfigBlock lab{1, 42, 2, 0.0f, 0.0f, 0xE7E7E7E702};
  const auto bytes = crtp::encode_config_block(lab).value();
  EXPECT_EQ(c.ask<crtp::MemWriteReply>(crtp::MemWriteRequest{0, 0, bytes}).status, 0);
  EXPECT_EQ(c.cf.memory().boot_config().radio_channel, 80);
  Client rebooted{"crazyflie21.yaml", {}, c.cf.non_volatile()};
  EXPECT_EQ(rebooted.cf.memory().boot_config(), lab);
  // A damaged block is replaced by the defaults at boot.
  EXPECT_EQ(rebooted.ask<crtp::MemWriteReply>(crtp::MemWriteRequest{0, 5, {0x00}}).status, 0);
  Client damaged{"crazyflie21.yaml", {}, rebooted.cf.non_volatile()};
  EXPECT_EQ(damaged.cf.memory().boot_config(), crtp::ConfigBlock{});
  // The tester: reads the address's low byte, counts bytes written that differ.
  EXPECT_EQ(c.ask<crtp::MemReadReply>(crtp::MemReadRequest{2, 254, 4}).data, (std::vector<std::uint8_t>{254, 255, 0, 1}));
  EXPECT_EQ(c.ask<crtp::MemWriteReply>(crtp::MemWriteRequest{2, 10, {10, 11, 99}}).status, 0);
  EXPECT_EQ(c.cf.memory().tester_write_errors(), 1u);
  // The deck memory of a vehicle without decks: the info section's version, then nothing; no deck to write.
  EXPECT_EQ(c.ask<crtp::MemReadReply>(crtp::MemReadRequest{3, 0, 4}).data, (std::vector<std::uint8_t>{2, 0, 0, 0}));
  EXPECT_EQ(c.ask<crtp::MemReadReply>(crtp::MemReadRequest{3, 0x10000000, 4}).status, crtp::kMemStatusIo);
  EXPECT_EQ(c.ask<crtp::MemWriteReply>(crtp::MemWriteRequest{3, 0x10000000, {1}}).status, crtp::kMemStatusIo);
}

TEST(OnboardTelemetry, TheBatteryDrainsUnderTheMotorsAndShutsTheVehicleDown) {
  BatteryParams low;
  low.initial_charge = 0.03;  // about 3.23 V at rest
  Client c{"crazyflie21.yaml", low};
  c.run(0.01);
  c.cf.receive(rpyt(0.0f, 0.0f, 0.0f, 0.0f), c.now);
  const float hover = test::hover_pwm(c.vehicle);
  const double rest_v = c.cf.battery().terminal_v();
  double loaded_v = rest_v;
  bool went_low = false;
  for (int k = 0; k < 300 && !c.cf.battery().shut_down(); ++k) {  // a setpoint every 100 ms, inside the watchdog
    c.cf.receive(rpyt(0.0f, 0.0f, 0.0f, hover), c.now);
    c.run(0.1);
    loaded_v = std::min(loaded_v, c.cf.onboard_state().vbat_v);
    went_low = went_low || c.cf.battery().state() == PmState::kLowPower;
  }
  EXPECT_LT(loaded_v, 3.0) << "the hover's 2.4 A sag the low cell below the critical voltage";
  EXPECT_TRUE(went_low) << "lowPower first";
  EXPECT_TRUE(c.cf.battery().shut_down()) << "below 3.0 V under load for 5 s in lowPower";
  EXPECT_EQ(c.cf.onboard_state().pm_state, static_cast<int>(PmState::kShutDown));
  EXPECT_FALSE(c.cf.onboard_state().can_fly);
  c.cf.receive(rpyt(0.0f, 0.0f, 0.0f, hover), c.now);
  c.run(0.1);
  EXPECT_EQ(c.cf.motors().force_n.sum(), 0.0) << "shut down for good";
}

}  // namespace
}  // namespace pogo::emulator
