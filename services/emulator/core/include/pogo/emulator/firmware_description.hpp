#pragma once
// What an emulated Crazyflie's firmware serves its clients: its log and param TOCs (names, types, the params' flags
// and the value each reads after boot), as a firmware build compiles them in. Read from a file (deploy/firmware/):
//
//   log:     # in TOC order: an item's id is its position
//     - [pm.vbat, float]                        # group.name, type as cflib names it (uint8_t .. int32_t, float, FP16)
//   params:
//     - [pm.lowVoltage, float, "cp", 3.2]       # group.name, type (also 64-bit and double), flags, the value
//
// Flags: r read-only, c core, p persistent (the firmware's PARAM_RONLY, PARAM_CORE and PARAM_PERSISTENT; a persistent
// param carries the TOC's extended bit and answers its extended type). Every item is checked at load: a name that is
// not group.name or too long for a TOC item (26 bytes with both NULs), a name twice, a type the subsystem does not
// have, a flag that does not exist, a value its type cannot hold: a config::ParamError naming the file, the list and
// the index.

#include <filesystem>
#include <string>
#include <vector>
#include <yaml-cpp/yaml.h>

#include "pogo/crtp/var_types.hpp"

namespace pogo::emulator {

struct FirmwareLogItem {
  std::string group;
  std::string name;
  crtp::VarType type = crtp::VarType::kUint8;
  std::string full_name() const { return group + "." + name; }
};

struct FirmwareParamItem {
  std::string group;
  std::string name;
  crtp::VarType type = crtp::VarType::kUint8;
  bool read_only = false;
  bool core = false;
  bool persistent = false;
  double value = 0.0;  ///< what it reads after boot (its default)
  std::string full_name() const { return group + "." + name; }
};

struct FirmwareDescription {
  std::vector<FirmwareLogItem> log;
  std::vector<FirmwareParamItem> params;
};

FirmwareDescription read_firmware_description(const YAML::Node& root, const std::string& file_name);
FirmwareDescription load_firmware_description(const std::filesystem::path& file);

}  // namespace pogo::emulator
