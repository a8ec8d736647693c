#pragma once
// The names of the emulator's actions in the tools' vocabulary (pogo emulator ACTION, the emulator's log): the
// IDL's labels with '-' for '_' (EMULATOR_FREEZE_MOCAP: freeze-mocap).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pogo/graph/samples.hpp"

namespace pogo::graph {

inline std::string emulator_action_name(EmulatorAction a) {
  std::string name(enum_label(a));
  for (char& c : name) c = c == '_' ? '-' : c;
  return name;
}

/// Every action's name, in the IDL's order.
inline std::vector<std::string> emulator_action_names() {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < EnumTraits<EmulatorAction>::count; ++i) out.push_back(emulator_action_name(static_cast<EmulatorAction>(i)));
  return out;
}

/// The action named `name` (emulator_action_name's inverse), or nullopt.
inline std::optional<EmulatorAction> emulator_action_of(std::string_view name) {
  for (std::size_t i = 0; i < EnumTraits<EmulatorAction>::count; ++i) {
    if (name == emulator_action_name(static_cast<EmulatorAction>(i))) return static_cast<EmulatorAction>(i);
  }
  return std::nullopt;
}

}  // namespace pogo::graph
