#pragma once
// The plant emulator's parameters (deploy/emulator_params.yaml): the vehicles, the plant parameter
// file, the emulated mocap and the onboard attitude controller. Every key is required; an unknown,
// missing or out-of-range key is a pogo::config::ParamError naming the file and the key.
//
// vehicles is a list, as in the mocap bridge's file; its i-th entry takes CRTP datagrams on UDP port
// crtp_base_port + i and, when firmware.client_base_port is not 0, on client_base_port + i as well (where cflib's UDP
// scan looks: 19850..19859). Its vehicle_id is both its graph vehicle id and its NatNet rigid-body streaming id.
// plant_params_file and firmware.description_file are relative to the folder of the emulator file.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>
#include <yaml-cpp/yaml.h>

#include "pogo/emulator/attitude_controller.hpp"
#include "pogo/emulator/mocap.hpp"
#include "pogo/emulator/vehicle_sim.hpp"
#include "pogo/model/params.hpp"
#include "pogo/natnet/model_def.hpp"

namespace pogo::emulator {

struct VehicleSlot {
  VehicleId id = 1;
  std::string rigid_body_name = "cf1";
  Eigen::Vector3d start_m{0.0, 0.0, 0.1};
  double start_yaw_rad = 0.0;
  std::uint16_t crtp_port = 19950;
  std::uint16_t client_port = 0;  ///< 0: none
};

struct EmulatorParams {
  std::vector<VehicleSlot> vehicles;
  std::uint16_t crtp_base_port = 19950;
  StandParams stand;  ///< every vehicle's, under its start pose
  std::filesystem::path plant_params_file;
  std::uint64_t seed = 1;
  MocapParams mocap;
  AttitudeGains attitude;
  BatteryParams battery;  ///< every vehicle's
  FirmwareConfig firmware;  ///< every vehicle's
  std::filesystem::path firmware_file;
  std::uint16_t client_base_port = 0;
  double receive_loss = 0.0;  ///< every vehicle's VehicleFaults::receive_loss
  /// Ids, names and ports unique, at least one vehicle, ports from the base, the model definitions and a frame of every
  /// vehicle each within one NatNet datagram (the protocol's own bound); throws invalid_argument. The graph's bound,
  /// the DDS profiles' instances per endpoint, is the service's to check (it owns the endpoints).
  void validate() const;
};

/// The physics the emulator flies: the vehicle (with its noise) and the integrator of the plant file.
/// Its controller, BHC and scenario sections are read and checked but belong to `pogo sim`; the
/// emulator always steps at 1 ms.
struct PlantSetup {
  model::QuadParams vehicle;
  model::Integrator integrator = model::Integrator::kRk4;
};

/// `root` is the parsed file; `file_name` names it in errors; relative paths are taken from base_dir.
EmulatorParams read_emulator_params(const YAML::Node& root, const std::string& file_name,
                                    const std::filesystem::path& base_dir);
EmulatorParams load_emulator_params(const std::filesystem::path& file);
PlantSetup load_plant(const EmulatorParams& params);

/// The configuration of vehicle `index`, with its own seed derived from the emulator's.
VehicleConfig vehicle_config(const EmulatorParams& params, std::size_t index, const PlantSetup& plant);
/// What the emulated Motive describes in MODELDEF: one rigid body per vehicle, no markers.
natnet::ModelDef model_def(const EmulatorParams& params);

}  // namespace pogo::emulator
