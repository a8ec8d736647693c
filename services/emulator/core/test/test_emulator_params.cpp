// The emulator's parameter file: the shipped one loads, and mistakes name the file and the key.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "emulator_test_support.hpp"

namespace pogo::emulator {
namespace {

const char* const kGood = R"(
seed: 7
plant_params_file: params/crazyflie21_pogo.yaml
crtp_base_port: 20000
stand: {enabled: false, capture_radius_m: 0.02, max_arrival_speed_mps: 0.5, restitution: 0.2}
vehicles:
  - {vehicle_id: 1, rigid_body_name: cf1, start_m: [0.0, 0.0, 0.1], start_yaw_rad: 0.0}
  - {vehicle_id: 5, rigid_body_name: "pogo two", start_m: [1.0, 0.0, 0.1], start_yaw_rad: 1.5}
mocap: {rate_hz: 120, latency_s: 0.01, position_noise_m: 0.001, drop_probability: 0.1, up_axis: y, clock_hz: 10000000}
attitude_controller:
  k_rot_nmprad: [0.007, 0.007, 0.008]
  k_rate_nmsprad: [0.00115, 0.00115, 0.002]
  gyro_noise_radps: 0.01
battery: {capacity_mah: 250, internal_resistance_ohm: 0.15, initial_charge: 0.5, low_voltage_v: 3.3,
          critical_voltage_v: 3.1, low_timeout_s: 2}
firmware: {description_file: firmware/minimal.yaml, protocol_version: 12, auto_arm: false, client_base_port: 30000, receive_loss: 0.2}
)";

EmulatorParams parse(const std::string& yaml) {
  return read_emulator_params(YAML::Load(yaml), "test.yaml", test::deploy_dir());
}

std::string error_of(const std::string& yaml) {
  try {
    parse(yaml);
  } catch (const config::ParamError& e) {
    return e.what();
  }
  return "no error";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

TEST(EmulatorParams, ShippedFileLoadsWithItsPlant) {
  const EmulatorParams p = load_emulator_params(test::deploy_dir() / "emulator_params.yaml");
  ASSERT_EQ(p.vehicles.size(), 1u);
  EXPECT_EQ(p.vehicles[0].id, 1);
  EXPECT_EQ(p.vehicles[0].rigid_body_name, "cf1");
  EXPECT_EQ(p.vehicles[0].crtp_port, p.crtp_base_port);
  EXPECT_EQ(p.mocap.rate_hz, 60.0);
  EXPECT_EQ(p.mocap.clock_hz, 1'000'000u);
  EXPECT_TRUE(p.mocap.y_up) << "as deploy/mocap_bridge.yaml expects";
  const PlantSetup plant = load_plant(p);
  EXPECT_DOUBLE_EQ(plant.vehicle.mass_kg, 0.033);
  EXPECT_EQ(plant.integrator, model::Integrator::kRk4);
  VehicleSim sim(vehicle_config(p, 0, plant), plant.vehicle, 0);
  sim.advance_to(100 * test::kMs);
  EXPECT_TRUE(sim.truth().on_stand);
}

TEST(EmulatorParams, ReadsEveryKey) {
  const EmulatorParams p = parse(kGood);
  ASSERT_EQ(p.vehicles.size(), 2u);
  EXPECT_EQ(p.vehicles[1].id, 5);
  EXPECT_EQ(p.vehicles[1].rigid_body_name, "pogo two");
  EXPECT_EQ(p.vehicles[1].crtp_port, 20001);
  EXPECT_DOUBLE_EQ(p.vehicles[1].start_yaw_rad, 1.5);
  EXPECT_FALSE(p.stand.enabled);
  EXPECT_DOUBLE_EQ(p.stand.capture_radius_m, 0.02);
  EXPECT_DOUBLE_EQ(p.stand.max_arrival_speed_mps, 0.5);
  EXPECT_DOUBLE_EQ(p.stand.restitution, 0.2);
  EXPECT_EQ(p.plant_params_file, test::deploy_dir() / "params/crazyflie21_pogo.yaml");
  EXPECT_TRUE(p.mocap.y_up);
  EXPECT_EQ(p.mocap.rate_hz, 120.0);
  EXPECT_EQ(p.mocap.clock_hz, 10'000'000u);
  EXPECT_DOUBLE_EQ(p.attitude.gyro_noise_radps, 0.01);
  EXPECT_DOUBLE_EQ(p.battery.initial_charge, 0.5);
  EXPECT_DOUBLE_EQ(p.battery.low_voltage_v, 3.3);
  EXPECT_DOUBLE_EQ(p.battery.low_timeout_s, 2.0);
  const PlantSetup plant = load_plant(p);
  EXPECT_DOUBLE_EQ(vehicle_config(p, 1, plant).battery.critical_voltage_v, 3.1);
  EXPECT_NE(vehicle_config(p, 0, plant).seed, vehicle_config(p, 1, plant).seed);
  EXPECT_EQ(p.firmware.protocol_version, 12);
  EXPECT_FALSE(p.firmware.auto_arm);
  EXPECT_EQ(p.firmware.description->log.size(), 17u);  // minimal.yaml
  EXPECT_EQ(p.vehicles[1].client_port, 30001);
  EXPECT_DOUBLE_EQ(p.receive_loss, 0.2);
  EXPECT_EQ(vehicle_config(p, 1, plant).firmware.protocol_version, 12);
  const natnet::ModelDef def = model_def(p);
  ASSERT_EQ(def.rigid_bodies.size(), 2u);
  EXPECT_EQ(def.rigid_bodies[1].name, "pogo two");
  EXPECT_EQ(def.rigid_bodies[1].id, 5);
}

TEST(EmulatorParams, MistakesNameTheFileAndTheKey) {
  const std::string good = kGood;
  const auto expect_error = [&](const std::string& yaml, const std::string& want) {
    const std::string e = error_of(yaml);
    EXPECT_NE(e.find("test.yaml"), std::string::npos) << e;
    EXPECT_NE(e.find(want), std::string::npos) << "want '" << want << "' in: " << e;
  };
  expect_error(good + "extra: 1\n", "key 'extra': unknown key");
  expect_error(replaced(good, "up_axis: y", "up_axis: x"), "mocap.up_axis");
  expect_error(replaced(good, "rate_hz: 120", "rate_hz: 0"), "mocap.rate_hz");
  expect_error(replaced(good, "vehicle_id: 5", "id: 5"), "vehicles[1].vehicle_id': missing");
  expect_error(replaced(good, "vehicle_id: 5", "vehicle_id: 5, extra: 1"), "vehicles[1].extra': unknown key");
  expect_error(replaced(good, "vehicle_id: 5", "vehicle_id: 1"), "vehicles[1].vehicle_id: 1 is used twice");
  expect_error(replaced(good, "rigid_body_name: cf1", "rigid_body_name: [a, b]"), "vehicles[0].rigid_body_name': must be a word");
  expect_error(replaced(good, "rigid_body_name: cf1, ", ""), "vehicles[0].rigid_body_name': missing");
  expect_error(replaced(good, "start_m: [0.0, 0.0, 0.1]", "start_m: [0.0, 0.0, -0.1]"), "vehicles[0].start_m");
  expect_error(replaced(good, "vehicles:\n", "vehicles: []\nunused:\n"), "key 'vehicles': must be a non-empty list");
  expect_error(replaced(good, "crtp_base_port: 20000", "crtp_base_port: 65535"), "crtp_base_port");
  expect_error(replaced(good, "gyro_noise_radps: 0.01", "gyro_noise_radps: .nan"), "gyro_noise_radps");
  expect_error(replaced(good, "k_rot_nmprad: [0.007, 0.007, 0.008]", "k_rot_nmprad: [0.007, 0.0, 0.008]"),
               "k_rot_nmprad");
  expect_error(replaced(good, "enabled: false", "enabled: maybe"), "stand.enabled");
  expect_error(replaced(good, "capture_radius_m: 0.02", "capture_radius_m: 0.5"), "stand.capture_radius_m");
  expect_error(replaced(good, "restitution: 0.2", "restitution: -1"), "stand.restitution");
  expect_error(replaced(good, ", restitution: 0.2", ""), "stand.restitution");
  expect_error(replaced(good, "critical_voltage_v: 3.1", "critical_voltage_v: 3.4"), "battery.critical_voltage_v");
  expect_error(replaced(good, "initial_charge: 0.5", "initial_charge: 1.5"), "battery.initial_charge");
  expect_error(replaced(good, "protocol_version: 12", "protocol_version: 9"), "firmware.protocol_version");
  expect_error(replaced(good, "client_base_port: 30000", "client_base_port: 20001"), "client_base_port");
  expect_error(replaced(good, "client_base_port: 30000", "client_base_port: 80"), "firmware.client_base_port");
  expect_error(replaced(good, "receive_loss: 0.2", "receive_loss: 1"), "firmware.receive_loss");
  EXPECT_NE(error_of(replaced(good, "firmware/minimal.yaml", "firmware/none.yaml")).find("none.yaml: cannot open the firmware description"),
            std::string::npos);
  EXPECT_THROW(load_emulator_params("/nonexistent/emulator.yaml"), config::ParamError);
}

TEST(FirmwareDescription, TheShippedOnesLoadAndMistakesNameTheFileAndTheItem) {
  for (const char* f : {"crazyflie21.yaml", "crazyflie_sitl.yaml", "minimal.yaml"}) {
    const FirmwareDescription d = load_firmware_description(test::deploy_dir() / "firmware" / f);
    EXPECT_TRUE(std::any_of(d.log.begin(), d.log.end(), [](const auto& i) { return i.full_name() == "motor.m1"; })) << f;
    EXPECT_TRUE(std::any_of(d.params.begin(), d.params.end(), [](const auto& i) { return i.full_name() == "stabilizer.stop"; })) << f;
  }
  const auto error = [](const std::string& yaml) {
    try {
      read_firmware_description(YAML::Load(yaml), "fw.yaml");
    } catch (const config::ParamError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string ok = "log: [[pm.vbat, float]]\nparams: [[pm.lowVoltage, float, cp, 3.2]]\n";
  EXPECT_EQ(error(ok), "no error");
  EXPECT_EQ(error("log: [[pm.vbat, double]]\nparams: []\n"),
            "fw.yaml: log[0]: type 'double' is not a log type (uint8_t, uint16_t, uint32_t, int8_t, int16_t, int32_t, float, FP16)");
  EXPECT_EQ(error("log: [[vbat, float]]\nparams: []\n"), "fw.yaml: log[0]: 'vbat' is not group.name");
  EXPECT_EQ(error("log: [[pm.vbat, float], [pm.vbat, float]]\nparams: []\n"), "fw.yaml: log[1]: 'pm.vbat' is listed twice");
  EXPECT_EQ(error("log: []\nparams: [[pm.x, uint8_t, q, 0]]\n"), "fw.yaml: params[0]: flag 'q' does not exist (r read-only, c core, p persistent)");
  EXPECT_NE(error("log: []\nparams: [[pm.x, uint8_t, '', 300]]\n").find("params[0]"), std::string::npos);
  EXPECT_EQ(error("log: []\nparams: [[pm.x, uint8_t, '', abc]]\n"), "fw.yaml: params[0]: value 'abc' is not a number");
  EXPECT_EQ(error("log: []\n"), "fw.yaml: params: missing");
  EXPECT_EQ(error("log: []\nparams: []\nextra: 1\n"), "fw.yaml: extra: unknown key (log and params are known)");
  EXPECT_NE(error("log: [[averyveryverylonggroup.andalongname, float]]\nparams: []\n").find("does not fit a TOC item"), std::string::npos);
}


// No cap of the emulator's own: a fleet is bounded by what NatNet carries in one datagram (and, in the service, by the
// DDS profile's instances), not by a count picked here.
std::string fleet(int n, int name_chars) {
  std::string list;
  for (int i = 1; i <= n; ++i) {
    std::string name = "cf" + std::to_string(i);
    name.resize(static_cast<std::size_t>(name_chars), 'x');
    list += "  - {vehicle_id: " + std::to_string(i) + ", rigid_body_name: " + name + ", start_m: [" + std::to_string(0.6 * (i % 10)) +
            ", " + std::to_string(0.6 * (i / 10)) + ", 0.1], start_yaw_rad: 0.0}\n";
  }
  std::string yaml = kGood;
  const auto from = yaml.find("  - {vehicle_id: 1");
  const auto to = yaml.find("mocap:");
  return yaml.replace(from, to - from, list);
}

TEST(EmulatorParams, AFleetIsBoundedByWhatNatNetCarries) {
  const EmulatorParams p = parse(fleet(200, 8));
  ASSERT_EQ(p.vehicles.size(), 200u);
  EXPECT_EQ(p.vehicles[199].crtp_port, 20199);
  // 300 bodies named with 255 characters: their descriptions are ~80 KB, beyond one NatNet message.
  EXPECT_NE(error_of(fleet(300, 255)).find("vehicles: the descriptions of 300 rigid bodies do not fit one NatNet model definition"),
            std::string::npos)
      << error_of(fleet(300, 255));
  // Beyond the ports above the base: refused naming crtp_base_port.
  EXPECT_NE(error_of(replaced(fleet(200, 8), "crtp_base_port: 20000", "crtp_base_port: 65400")).find("crtp_base_port"), std::string::npos);
}

}  // namespace
}  // namespace pogo::emulator
