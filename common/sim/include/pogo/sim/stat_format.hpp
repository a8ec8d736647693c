#pragma once
// The text of a statistic in the study's tables: "2.7 ± 0.3" for a mean with its 95 % interval, "12.3 ± 0.4 %" for
// a saving, "n/a" for what was not measured.

#include <string>

#include "pogo/sim/statistics.hpp"

namespace pogo::sim {

std::string num(double x, int digits = 3);
std::string pct(double x);
std::string saving_text(const Saving& s);
std::string mean_ci(const Stats& s, int digits);

}  // namespace pogo::sim
