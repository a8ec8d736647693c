#include "pogo/sim/stat_format.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace pogo::sim {

std::string num(double x, int digits) {
  if (!std::isfinite(x)) return "n/a";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << x;
  return s.str();
}

std::string pct(double x) { return std::isfinite(x) ? num(100.0 * x, 1) + " %" : "n/a"; }

std::string saving_text(const Saving& s) {
  if (!std::isfinite(s.value)) return "n/a";
  return std::isfinite(s.ci95) ? num(100.0 * s.value, 1) + " ± " + num(100.0 * s.ci95, 1) + " %" : pct(s.value);
}

std::string mean_ci(const Stats& s, int digits) {
  if (!std::isfinite(s.mean)) return "n/a";
  return std::isfinite(s.ci95) ? num(s.mean, digits) + " ± " + num(s.ci95, digits) : num(s.mean, digits);
}

}  // namespace pogo::sim
