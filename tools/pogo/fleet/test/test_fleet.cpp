// A fleet described once: the shipped descriptions load, mistakes name the key, and the generated launch file is
// what the services themselves accept (each --set applied to its shipped parameter file and read by its own loader).
#include <gtest/gtest.h>

#include <map>

#include "pogo/controller/params.hpp"
#include "pogo/emulator/emulator_params.hpp"
#include "pogo/fleet/fleet.hpp"
#include "pogo/fleet/fleet_launch.hpp"
#include "pogo/launch/launch_file.hpp"
#include "pogo/mocap_bridge/pose_mapper.hpp"
#include "pogo/radio_bridge/params.hpp"
#include "pogo/test_support/temp_dir.hpp"

namespace pogo::fleet {
namespace {

const std::string kDeploy = POGO_DEPLOY_DIR;

Fleet shipped(const std::string& name) { return load_fleet(config::ParamFile::load(kDeploy + "/fleets/" + name)); }

std::string error_of(const std::string& from, const std::string& to) {
  std::string text = test_support::read_text(kDeploy + "/fleets/grid_50.yaml");
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  try {
    load_fleet(config::ParamFile::from_string(text, "f.yaml"));
  } catch (const config::ParamError& e) {
    return e.what();
  }
  return "no error";
}

/// The process's parameter file with its command's --set overrides applied, as service_main does.
config::ParamFile params_of(const launch::ProcessSpec& p) {
  std::string file;
  std::vector<std::string> sets;
  for (std::size_t i = 1; i + 1 < p.command.size(); ++i) {
    if (p.command[i] == "--config") file = p.command[i + 1];
    if (p.command[i] == "--set") sets.push_back(p.command[i + 1]);
  }
  config::ParamFile f = config::ParamFile::load(file);
  f.set_all(sets);
  return f;
}

std::vector<std::string> values_of(const launch::ProcessSpec& p, const std::string& option) {
  std::vector<std::string> out;
  for (std::size_t i = 1; i + 1 < p.command.size(); ++i) {
    if (p.command[i] == option) out.push_back(p.command[i + 1]);
  }
  return out;
}

TEST(Fleet, TheShippedGridHasFiftyVehiclesOnTheirSpots) {
  const Fleet f = shipped("grid_50.yaml");
  ASSERT_EQ(f.vehicles.size(), 50u);
  EXPECT_EQ(f.vehicles[10].id, 11);
  EXPECT_EQ(f.vehicles[10].rigid_body_name, "cf11");
  EXPECT_TRUE(f.vehicles[10].spot_m.isApprox(Eigen::Vector2d(0.0, 0.6)));
  EXPECT_TRUE(f.vehicles[49].spot_m.isApprox(Eigen::Vector2d(5.4, 2.4)));
  EXPECT_TRUE(f.vehicles[49].stand_m.isApprox(Eigen::Vector2d(5.4, 2.1)));
  EXPECT_TRUE(f.arena_min_m.isApprox(Eigen::Vector3d(-0.5, -0.8, 0.05))) << "the stands inside the arena";
  EXPECT_TRUE(f.arena_max_m.isApprox(Eigen::Vector3d(5.9, 2.9, 2.5)));
  EXPECT_EQ(f.link, LinkKind::kEmulated);
}

TEST(Fleet, TheLabFleetHasARadioPerVehicle) {
  const Fleet f = shipped("lab_4.yaml");
  ASSERT_EQ(f.vehicles.size(), 4u);
  EXPECT_EQ(f.vehicles[0].radio_uri, "radio://0/80/2M/E7E7E7E701");
  EXPECT_EQ(f.vehicles[3].radio_uri, "radio://3/80/2M/E7E7E7E704");
}

TEST(Fleet, MistakesNameTheKey) {
  EXPECT_NE(error_of("count: 50", "count: 129").find("key 'vehicles.count': an emulated fleet has at most 128 vehicles"), std::string::npos);
  EXPECT_NE(error_of("count: 50", "count: 0").find("'vehicles.count'"), std::string::npos);
  EXPECT_NE(error_of("first_id: 1", "first_id: 65500").find("'vehicles.count': ids 65500 .. 65549 go beyond 65535"), std::string::npos);
  EXPECT_NE(error_of("\"cf{id}\"", "cf").find("'vehicles.rigid_body_name': must contain {id}"), std::string::npos);
  EXPECT_NE(error_of("\"cf{id}\"", "\"cf {id}\"").find("'vehicles.rigid_body_name'"), std::string::npos);
  EXPECT_NE(error_of("spacing_m: 0.6", "spacing_m: 0.1").find("'layout.spacing_m'"), std::string::npos);
  EXPECT_NE(error_of("origin_m: [0.0, 0.0, 0.1]", "origin_m: [0.0, 0.0, -0.1]").find("'layout.origin_m'"), std::string::npos);
  EXPECT_NE(error_of("stand_offset_m: [0.0, -0.3]", "stand_offset_m: [0.0, 0.05]").find("'layout.stand_offset_m': must be 0.15 .. 10 m"),
            std::string::npos);
  EXPECT_NE(error_of("stand_offset_m: [0.0, -0.3]", "stand_offset_m: [0.0, -0.3, 0.0]").find("'layout.stand_offset_m': must be a list of 2"),
            std::string::npos);
  EXPECT_NE(error_of("address_base: E7E7E7E701", "address_base: E7E7").find("'radio.address_base'"), std::string::npos);
  EXPECT_NE(error_of("vehicles_per_radio: 1", "vehicles_per_radio: 16").find("'radio.vehicles_per_radio'"), std::string::npos);
  EXPECT_NE(error_of("emulators: 1", "emulators: 9").find("'radio.emulators'"), std::string::npos);
  EXPECT_NE(error_of("link: emulated", "link: crazyradio").find("no error"), std::string::npos) << "one emulator is fine for radios";
  EXPECT_NE(error_of("server_address: 127.0.0.1", "server_address: motive").find("'mocap.server_address'"), std::string::npos);
  EXPECT_NE(error_of("  max_height_m: 2.5\n", "  max_height_m: 2.5\n  floor: 0\n").find("'arena.floor': unknown key"), std::string::npos);
}

TEST(FleetLaunch, TheGeneratedGraphIsWhatEachServiceAccepts) {
  const Fleet f = shipped("grid_50.yaml");
  test_support::TempDir dir;
  const auto file = dir.path / "grid.launch.yaml";
  test_support::write_text(file, launch_file_text(f, kDeploy, "deploy/fleets/grid_50.yaml"));
  launch::LaunchFile lf = launch::load_launch_file(file);
  launch::apply_identity(lf, 2);
  EXPECT_EQ(lf.graph, "grid-50");
  ASSERT_NE(lf.find("recorder"), nullptr);  // the rest of the shipped graph, included
  ASSERT_NE(lf.find("estimator"), nullptr);

  const auto emulator = emulator::read_emulator_params(params_of(*lf.find("emulator")).node(), "emulator", kDeploy);
  ASSERT_EQ(emulator.vehicles.size(), 50u);
  EXPECT_EQ(emulator.crtp_base_port, 19950 + 2 * launch::kPortsPerDomain);
  EXPECT_EQ(emulator.vehicles[49].id, 50);
  EXPECT_EQ(emulator.vehicles[49].rigid_body_name, "cf50");
  EXPECT_TRUE(emulator.vehicles[49].start_m.isApprox(Eigen::Vector3d(5.4, 2.1, 0.1))) << "on its stand";

  const controller::Params controller = controller::load_params(params_of(*lf.find("controller")));
  ASSERT_EQ(controller.vehicle_ids.size(), 50u);
  EXPECT_EQ(controller.vehicle_ids.back(), 50);
  EXPECT_TRUE(controller.limits.goal_max_m.isApprox(f.arena_max_m));
  EXPECT_TRUE(controller.limits.goal_min_m.isApprox(f.arena_min_m));
  ASSERT_EQ(controller.stands.size(), 50u);
  EXPECT_EQ(controller.stands[49].vehicle_id, 50);
  EXPECT_TRUE(controller.stands[49].position_m.isApprox(emulator.vehicles[49].start_m)) << "where the emulator holds it";

  config::ParamFile mocap_file = params_of(*lf.find("mocap-bridge"));
  config::Section mocap = mocap_file.root();
  const auto bindings = mocap_bridge::load_bindings(mocap, "vehicles");
  ASSERT_EQ(bindings.size(), 50u);
  EXPECT_EQ(bindings[20].rigid_body_name, "cf21");
  EXPECT_EQ(mocap.section("natnet").integer_in_range("command_port", 1, 65535), 1510 + 2 * launch::kPortsPerDomain);

  // One link per vehicle, each on the emulator's port for it.
  const auto links = values_of(*lf.find("radio-bridge"), "--link");
  ASSERT_EQ(links.size(), 50u);
  for (std::size_t i = 0; i < links.size(); ++i) {
    EXPECT_EQ(links[i], std::to_string(i + 1) + "=udp://127.0.0.1:" + std::to_string(emulator.vehicles[i].crtp_port));
  }
}

TEST(FleetLaunch, ALabFleetDrivesItsRadiosWithoutAnEmulator) {
  const Fleet f = shipped("lab_4.yaml");
  test_support::TempDir dir;
  const auto file = dir.path / "lab.launch.yaml";
  test_support::write_text(file, launch_file_text(f, kDeploy, "lab_4.yaml"));
  const launch::LaunchFile lf = launch::load_launch_file(file);
  EXPECT_EQ(lf.find("emulator"), nullptr);
  EXPECT_EQ(values_of(*lf.find("radio-bridge"), "--link"),
            (std::vector<std::string>{"1=radio://0/80/2M/E7E7E7E701", "2=radio://1/80/2M/E7E7E7E702", "3=radio://2/80/2M/E7E7E7E703",
                                      "4=radio://3/80/2M/E7E7E7E704"}));
  config::ParamFile mocap = params_of(*lf.find("mocap-bridge"));
  EXPECT_EQ(mocap.root().section("natnet").word("server_address"), "192.168.1.100");
}

TEST(FleetLaunch, TwoEmulatorsShareTheFleetEachWithItsMocapBridge) {
  std::string text = test_support::read_text(kDeploy + "/fleets/grid_50.yaml");
  text.replace(text.find("emulators: 1"), 12, "emulators: 2");
  const Fleet f = load_fleet(config::ParamFile::from_string(text, "grid_50.yaml"));
  test_support::TempDir dir;
  const auto file = dir.path / "grid.launch.yaml";
  test_support::write_text(file, launch_file_text(f, kDeploy, "grid_50.yaml"));
  launch::LaunchFile lf = launch::load_launch_file(file);
  launch::apply_identity(lf, 1);
  std::map<int, int> crtp_port_of;  // vehicle -> its emulator's port for it
  for (const std::string name : {"emulator", "emulator-2"}) {
    ASSERT_NE(lf.find(name), nullptr) << name;
    const auto e = emulator::read_emulator_params(params_of(*lf.find(name)).node(), name, kDeploy);
    ASSERT_EQ(e.vehicles.size(), 25u) << name;
    for (const auto& v : e.vehicles) EXPECT_TRUE(crtp_port_of.emplace(v.id, v.crtp_port).second) << "vehicle " << v.id << " twice";
  }
  EXPECT_TRUE(lf.find("emulator-2")->required);
  for (const auto& [name, natnet] : {std::pair{"mocap-bridge", 1510}, std::pair{"mocap-bridge-2", 1512}}) {
    ASSERT_NE(lf.find(name), nullptr) << name;
    config::ParamFile mocap_file = params_of(*lf.find(name));
    config::Section mocap = mocap_file.root();
    EXPECT_EQ(mocap_bridge::load_bindings(mocap, "vehicles").size(), 25u) << name;
    EXPECT_EQ(mocap.section("natnet").integer_in_range("command_port", 1, 65535), natnet + launch::kPortsPerDomain) << name;
  }
  // The radio bridge's links are where each vehicle's emulator listens.
  const auto links = values_of(*lf.find("radio-bridge"), "--link");
  ASSERT_EQ(links.size(), 50u);
  for (int id = 1; id <= 50; ++id) {
    EXPECT_EQ(links[static_cast<std::size_t>(id - 1)], std::to_string(id) + "=udp://127.0.0.1:" + std::to_string(crtp_port_of.at(id)));
  }
}

TEST(FleetLaunch, SharedRadiosCarryFifteenVehiclesEachAndBroadcastThePoses) {
  const Fleet f = shipped("lab_30.yaml");
  test_support::TempDir dir;
  const auto file = dir.path / "lab.launch.yaml";
  test_support::write_text(file, launch_file_text(f, kDeploy, "lab_30.yaml"));
  const launch::LaunchFile lf = launch::load_launch_file(file);
  const auto links = values_of(*lf.find("radio-bridge"), "--link");
  ASSERT_EQ(links.size(), 30u);
  EXPECT_EQ(links[0], "1=radio://0/80/2M/E7E7E7E701");
  EXPECT_EQ(links[14], "15=radio://0/80/2M/E7E7E7E70F");
  EXPECT_EQ(links[15], "16=radio://1/80/2M/E7E7E7E710");
  EXPECT_EQ(links[29], "30=radio://1/80/2M/E7E7E7E71E");
  EXPECT_TRUE(radio_bridge::load_params(params_of(*lf.find("radio-bridge"))).pose_broadcast);
  // One radio per vehicle: each pose its own acknowledged external pose, as the shipped file says.
  const Fleet lab4 = shipped("lab_4.yaml");
  test_support::write_text(file, launch_file_text(lab4, kDeploy, "lab_4.yaml"));
  EXPECT_FALSE(radio_bridge::load_params(params_of(*launch::load_launch_file(file).find("radio-bridge"))).pose_broadcast);
}

}  // namespace
}  // namespace pogo::fleet
