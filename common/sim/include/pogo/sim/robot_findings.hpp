#pragma once
// The paper's real-robot experiment (section VI-B) height by height, and the rule each statement is read as: the paper
// gives no numbers for these flights (its Fig. 10 is a plot), so a measured saving is held to what the text says.
// Shared by the sweep's robot-height comparison and by `pogo experiment heights`.

#include <optional>
#include <span>

namespace pogo::sim {

struct RobotFinding {
  double height_m;
  const char* paper;    ///< what the paper says of this height
  const char* expects;  ///< the rule the measured saving is held to
  enum class Rule { kBestWithoutBottomingOut, kSmallPositive, kNegative, kAboutEqual } rule;
};

std::span<const RobotFinding> robot_findings();

/// The finding of a height (within 1 mm), if the paper flew it.
std::optional<RobotFinding> robot_finding_at(double height_m);

/// Whether a measured whole-run saving (J) follows the rule; `best`: it is the best of the heights measured,
/// `bottomed_out`: some flight at this height reached the stick's stop.
bool finding_agrees(const RobotFinding& f, double saving_j, bool best, bool bottomed_out);

}  // namespace pogo::sim
