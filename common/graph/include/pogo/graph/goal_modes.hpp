#pragma once
// The names of the goal modes in the tools' and files' vocabulary (pogo goal --mode NAME, the goal store,
// the logs): the IDL's labels, except that the emergency stop is "estop" as on cfclient and Crazyswarm.

#include <optional>
#include <string_view>

#include "pogo/graph/samples.hpp"

namespace pogo::graph {

inline std::string_view goal_mode_name(GoalMode m) {
  return m == GoalMode::kEmergencyStop ? std::string_view("estop") : enum_label(m);
}

/// The mode named `name` (goal_mode_name's inverse), or nullopt.
inline std::optional<GoalMode> goal_mode_of(std::string_view name) {
  for (std::size_t i = 0; i < EnumTraits<GoalMode>::count; ++i) {
    const auto m = static_cast<GoalMode>(i);
    if (name == goal_mode_name(m)) return m;
  }
  return std::nullopt;
}

}  // namespace pogo::graph
