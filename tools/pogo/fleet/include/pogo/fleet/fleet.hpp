#pragma once
// A fleet: N vehicles described once (ids, rigid-body names, where each stands, how each is reached by radio, the
// flight volume), from which `pogo fleet generate` writes the launch file of the whole graph (fleet_launch.hpp), so
// that the mocap bridge, the emulator, the controller and the radio bridge can never disagree about the vehicles.
//
// The description is YAML, read strictly (every key required, errors name the file and the key):
//   fleet: NAME                       the graph's name (a launch file's graph:)
//   vehicles:
//     count: 50                       1 .. 65535; emulated, at most 128 (tools/pogo/launch kPortsPerDomain: the ports
//                                     of the graph on the next domain start 128 above this one's)
//     first_id: 1                     ids first_id .. first_id + count - 1 (each within 1 .. 65535)
//     rigid_body_name: "cf{id}"       Motive's rigid body (and VRPN tracker) name; {id} is replaced by the id
//   layout:                           a grid, row by row: vehicle i stands at origin + spacing * (i % columns, i / columns)
//     columns: 10
//     spacing_m: 0.6                  0.2 .. 10: a Crazyflie 2.1 is 0.13 m across its propellers
//     origin_m: [0.0, 0.0, 0.1]       the first spot; z is the height of the vehicles on their stands
//     stand_offset_m: [0.0, -0.3]     from each spot to its vehicle's stand (x, y; at least 0.15 m away: a bounce above
//                                     the stand would hit it): the emulated vehicle starts on it, the controller lands it
//                                     there
//   arena:                            the flight volume: the controller refuses goals outside it
//     margin_m: 0.5                   around the grid's spots, 0 .. 10
//     max_height_m: 2.5               0.1 .. 10
//   radio:
//     link: emulated                  emulated (udp:// to the emulator) or crazyradio
//     address_base: E7E7E7E701        crazyradio: vehicle i's 40-bit address is this + i (cflib's swarm convention)
//     channel: 80                     crazyradio: 0 .. 125
//     rate: 2M                        crazyradio: 250K, 1M, 2M
//     first_device: 0                 crazyradio: vehicle i uses dongle first_device + i / vehicles_per_radio
//     vehicles_per_radio: 1           crazyradio: 1 .. 15 (the most Bitcraze reports one Crazyradio serving, with
//                                     Crazyswarm); above 1 the radio bridge broadcasts the poses packed (pose_broadcast)
//     emulators: 1                    emulated: 1 .. 8 emulators, each with its own mocap bridge, sharing the vehicles in
//                                     consecutive groups (an emulator is one thread: two use both cores); crazyradio: 1
//   mocap:
//     server_address: 192.168.1.100   crazyradio: the Motive PC's address (emulated: the emulator on 127.0.0.1)

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "pogo/config/param_file.hpp"

namespace pogo::fleet {

/// The emulated graph's CRTP and NatNet ports are allocated per domain in blocks of this many (launch_file.hpp).
inline constexpr int kMaxEmulatedVehicles = 128;
/// Emulators of one graph: each takes two NatNet ports of the domain's block.
inline constexpr int kMaxEmulators = 8;

enum class LinkKind { kEmulated, kCrazyradio };

struct FleetVehicle {
  int id = 1;
  std::string rigid_body_name;
  Eigen::Vector2d spot_m = Eigen::Vector2d::Zero();  ///< x, y where it flies by default
  Eigen::Vector2d stand_m = Eigen::Vector2d::Zero(); ///< x, y of its stand (at Fleet::start_z_m)
  std::string radio_uri;                             ///< crazyradio: its radio:// URI; emulated: empty (ports are the launcher's)
  int emulator = 0;                                  ///< emulated: which emulator (0 .. emulators - 1) flies it
};

struct Fleet {
  std::string name;
  std::vector<FleetVehicle> vehicles;
  LinkKind link = LinkKind::kEmulated;
  double start_z_m = 0.1;
  Eigen::Vector3d arena_min_m = Eigen::Vector3d::Zero();  ///< the controller's goal box
  Eigen::Vector3d arena_max_m = Eigen::Vector3d::Zero();
  std::string mocap_server_address = "127.0.0.1";
  bool pose_broadcast = false;  ///< several vehicles share a Crazyradio: their poses go out packed, broadcast
  int emulators = 1;
};

/// Reads and checks a fleet description (config::ParamError naming the file and the key).
Fleet load_fleet(const config::ParamFile& file);

}  // namespace pogo::fleet
