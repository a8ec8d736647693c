#include "pogo/emulator/emulator_params.hpp"

#include <limits>
#include <set>
#include <stdexcept>

#include "pogo/config/param_file.hpp"
#include "pogo/emulator/crazyflie.hpp"
#include "pogo/emulator/seeds.hpp"
#include "pogo/model/step_guard.hpp"
#include "pogo/natnet/frame.hpp"
#include "pogo/sim/study_params.hpp"

namespace pogo::emulator {
namespace {

using config::ParamError;
using config::Section;

constexpr std::uint64_t kMocapStream = 0;
constexpr std::uint64_t kFirstVehicleStream = 1;
constexpr std::size_t kMaxNameChars = 255;  // NatNet's limit

VehicleSlot read_vehicle(Section s) {
  VehicleSlot v;
  v.id = static_cast<VehicleId>(s.integer_in_range("vehicle_id", 1, std::numeric_limits<VehicleId>::max()));
  v.rigid_body_name = s.word("rigid_body_name");
  if (v.rigid_body_name.size() > kMaxNameChars) s.fail("rigid_body_name", "must be 1 to 255 characters");
  v.start_m = s.vec3("start_m");
  if (v.start_m.z() <= 0.0) s.fail("start_m", "must be above the ground (z > 0)");
  v.start_yaw_rad = s.in_range("start_yaw_rad", -M_PI, M_PI);
  s.finish();
  return v;
}

MocapParams read_mocap(Section s) {
  MocapParams m;
  m.rate_hz = s.in_range("rate_hz", 1.0, 1000.0);
  m.latency_s = s.in_range("latency_s", 0.0, 1.0);
  m.position_noise_m = s.in_range("position_noise_m", 0.0, 0.1);
  m.drop_probability = s.in_range("drop_probability", 0.0, 0.99);
  m.y_up = s.choice("up_axis", {"y", "z"}) == "y";
  m.clock_hz = static_cast<std::uint64_t>(s.integer_in_range("clock_hz", 1000, 1'000'000'000));
  s.finish();
  return m;
}

StandParams read_stand(Section s) {
  StandParams t;
  t.enabled = s.boolean("enabled");
  t.capture_radius_m = s.in_range("capture_radius_m", 1e-3, 0.2);
  t.max_arrival_speed_mps = s.in_range("max_arrival_speed_mps", 0.01, 5.0);
  t.restitution = s.in_range("restitution", 0.0, 1.0);
  s.finish();
  return t;
}

BatteryParams read_battery(Section s) {
  BatteryParams b;
  b.capacity_mah = s.in_range("capacity_mah", 10.0, 10000.0);
  b.internal_resistance_ohm = s.in_range("internal_resistance_ohm", 0.0, 5.0);
  b.initial_charge = s.in_range("initial_charge", 0.0, 1.0);
  b.low_voltage_v = s.in_range("low_voltage_v", 2.5, 4.1);
  b.critical_voltage_v = s.in_range("critical_voltage_v", 2.5, 4.1);
  b.low_timeout_s = s.in_range("low_timeout_s", 0.0, 600.0);
  if (b.critical_voltage_v >= b.low_voltage_v) s.fail("critical_voltage_v", "must be below low_voltage_v");
  s.finish();
  return b;
}

AttitudeGains read_attitude(Section s) {
  AttitudeGains g;
  g.k_rot_nmprad = s.vec3_positive("k_rot_nmprad");
  g.k_rate_nmsprad = s.vec3_positive("k_rate_nmsprad");
  g.gyro_noise_radps = s.in_range("gyro_noise_radps", 0.0, 10.0);
  s.finish();
  return g;
}

FirmwareConfig read_firmware(Section s, const std::filesystem::path& base_dir, std::filesystem::path& file,
                             std::uint16_t& client_base_port, double& receive_loss, std::size_t vehicles) {
  FirmwareConfig f;
  const std::filesystem::path described = s.word("description_file");
  file = described.is_absolute() ? described : base_dir / described;
  f.protocol_version = std::stoi(s.choice("protocol_version", {"7", "12"}));
  f.auto_arm = s.boolean("auto_arm");
  const int client = s.integer_in_range("client_base_port", 0, 65535 - static_cast<int>(vehicles) + 1);
  if (client != 0 && client < 1024) s.fail("client_base_port", "must be 0 (none) or a port from 1024");
  client_base_port = static_cast<std::uint16_t>(client);
  receive_loss = s.in_range("receive_loss", 0.0, 0.99);
  s.finish();
  f.description = std::make_shared<const FirmwareDescription>(load_firmware_description(file));
  return f;
}

}  // namespace

void EmulatorParams::validate() const {
  if (vehicles.empty()) throw std::invalid_argument("vehicles: at least one vehicle");
  std::set<VehicleId> ids;
  std::set<std::string> names;
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    const VehicleSlot& v = vehicles[i];
    const std::string who = "vehicles[" + std::to_string(i) + "]";
    if (!ids.insert(v.id).second) throw std::invalid_argument(who + ".vehicle_id: " + std::to_string(v.id) + " is used twice");
    if (!names.insert(v.rigid_body_name).second) {
      throw std::invalid_argument(who + ".rigid_body_name: '" + v.rigid_body_name + "' is used twice");
    }
    if (v.crtp_port != crtp_base_port + i) throw std::invalid_argument(who + ": CRTP port must be crtp_base_port + " + std::to_string(i));
    if (client_base_port != 0 && v.client_port != client_base_port + i) {
      throw std::invalid_argument(who + ": client port must be firmware.client_base_port + " + std::to_string(i));
    }
    VehicleConfig{v.id, v.start_m, v.start_yaw_rad, stand, 0, model::Integrator::kRk4, attitude, battery, firmware}.validate();
  }
  if (client_base_port != 0 && client_base_port < crtp_base_port + vehicles.size() && crtp_base_port < client_base_port + vehicles.size()) {
    throw std::invalid_argument("firmware.client_base_port: its ports overlap the vehicles' crtp_base_port ports");
  }
  if (!(receive_loss >= 0.0 && receive_loss < 1.0)) throw std::invalid_argument("firmware.receive_loss must be in [0, 1)");
  mocap.validate();
  attitude.validate();
  battery.validate();
  firmware.validate();
  // What NatNet itself can carry: a client fetches every description in one datagram and gets every body's pose in one
  // frame, so a fleet beyond that cannot be streamed at all (about 1,700 bodies with short names).
  natnet::FrameOfData frame;
  frame.rigid_bodies.resize(vehicles.size());
  if (!natnet::encode(frame, natnet::Bitstream::k4_1)) {
    throw std::invalid_argument("vehicles: " + std::to_string(vehicles.size()) + " rigid bodies do not fit one NatNet frame (65535 bytes)");
  }
  if (!natnet::encode(model_def(*this), natnet::Bitstream::k4_1)) {
    throw std::invalid_argument("vehicles: the descriptions of " + std::to_string(vehicles.size()) +
                                " rigid bodies do not fit one NatNet model definition (65535 bytes)");
  }
}

EmulatorParams read_emulator_params(const YAML::Node& root, const std::string& file_name,
                                    const std::filesystem::path& base_dir) {
  Section s(root, file_name, "");
  EmulatorParams out;
  out.seed = static_cast<std::uint64_t>(s.integer_in_range("seed", 0, std::numeric_limits<int>::max()));
  const std::filesystem::path plant = s.word("plant_params_file");
  out.plant_params_file = plant.is_absolute() ? plant : base_dir / plant;
  const std::vector<Section> list = s.sections("vehicles");
  out.crtp_base_port = static_cast<std::uint16_t>(
      s.integer_in_range("crtp_base_port", 1024, 65535 - static_cast<int>(list.size()) + 1));
  out.stand = read_stand(s.section("stand"));
  for (std::size_t i = 0; i < list.size(); ++i) {
    VehicleSlot v = read_vehicle(list[i]);
    v.crtp_port = static_cast<std::uint16_t>(out.crtp_base_port + i);
    out.vehicles.push_back(std::move(v));
  }
  out.mocap = read_mocap(s.section("mocap"));
  out.mocap.seed = derive_seed(out.seed, kMocapStream);
  out.attitude = read_attitude(s.section("attitude_controller"));
  out.battery = read_battery(s.section("battery"));
  out.firmware = read_firmware(s.section("firmware"), base_dir, out.firmware_file, out.client_base_port, out.receive_loss, list.size());
  for (std::size_t i = 0; i < out.vehicles.size() && out.client_base_port != 0; ++i) {
    out.vehicles[i].client_port = static_cast<std::uint16_t>(out.client_base_port + i);
  }
  s.finish();
  try {
    out.validate();
  } catch (const std::invalid_argument& e) {
    throw ParamError(file_name + ": " + e.what());
  }
  return out;
}

EmulatorParams load_emulator_params(const std::filesystem::path& file) {
  const config::ParamFile f = config::ParamFile::load(file);
  return read_emulator_params(f.node(), f.name(), file.parent_path());
}

PlantSetup load_plant(const EmulatorParams& params) {
  const config::ParamFile file = config::ParamFile::load(params.plant_params_file);
  const sim::QuadStudy study = sim::load_quad_study(file);
  try {  // the emulator steps its plants at the firmware's tick, not at the file's scenario.dt_s
    model::check_step_resolves_contact(study.vehicle.pogo, study.vehicle.mass_kg, study.scenario.integrator,
                                       Crazyflie::kTickS);
  } catch (const std::invalid_argument& e) {
    throw ParamError(file.name() + " (stepped at the emulator's 1 ms tick): " + e.what());
  }
  return PlantSetup{study.vehicle, study.scenario.integrator};
}

VehicleConfig vehicle_config(const EmulatorParams& params, std::size_t index, const PlantSetup& plant) {
  const VehicleSlot& v = params.vehicles.at(index);
  return VehicleConfig{v.id,           v.start_m,   v.start_yaw_rad,  params.stand,
                       derive_seed(params.seed, kFirstVehicleStream + index), plant.integrator,
                       params.attitude, params.battery, params.firmware};
}

natnet::ModelDef model_def(const EmulatorParams& params) {
  natnet::ModelDef m;
  for (const VehicleSlot& v : params.vehicles) {
    natnet::RigidBodyDescription d;
    d.name = v.rigid_body_name;
    d.id = v.id;
    m.rigid_bodies.push_back(std::move(d));
  }
  return m;
}

}  // namespace pogo::emulator
