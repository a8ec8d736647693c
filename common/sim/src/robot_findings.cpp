#include "pogo/sim/robot_findings.hpp"

#include <array>
#include <cmath>

namespace pogo::sim {
namespace {

constexpr std::array<RobotFinding, 5> kFindings{{
    {0.3, "the optimal height: no energy lost to over-compression, minimal recovery", "the best saving of the five, no bottoming out",
     RobotFinding::Rule::kBestWithoutBottomingOut},
    {0.4, "the inflection point: only a slight advantage while bouncing", "a small positive saving (0 to 10 %)",
     RobotFinding::Rule::kSmallPositive},
    {0.5, "bouncing performs worse than hovering (over-compression, imperfect bounces, recovery)", "a negative saving",
     RobotFinding::Rule::kNegative},
    {0.6, "hovering and bouncing about equal (long recovery between bounces)", "a saving within +-5 %", RobotFinding::Rule::kAboutEqual},
    {0.7, "hovering and bouncing about equal (long recovery between bounces)", "a saving within +-5 %", RobotFinding::Rule::kAboutEqual},
}};

}  // namespace

std::span<const RobotFinding> robot_findings() { return kFindings; }

std::optional<RobotFinding> robot_finding_at(double height_m) {
  for (const RobotFinding& f : kFindings) {
    if (std::abs(f.height_m - height_m) < 1e-3) return f;
  }
  return std::nullopt;
}

bool finding_agrees(const RobotFinding& f, double saving_j, bool best, bool bottomed_out) {
  if (!std::isfinite(saving_j)) return false;
  switch (f.rule) {
    case RobotFinding::Rule::kBestWithoutBottomingOut: return best && !bottomed_out;
    case RobotFinding::Rule::kSmallPositive: return saving_j > 0.0 && saving_j <= 0.10;
    case RobotFinding::Rule::kNegative: return saving_j < 0.0;
    case RobotFinding::Rule::kAboutEqual: return std::abs(saving_j) <= 0.05;
  }
  return false;
}

}  // namespace pogo::sim
