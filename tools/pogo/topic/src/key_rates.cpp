#include "pogo/topic/key_rates.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

namespace pogo::topic {
namespace {

// Below this share of the median, a vehicle is named as slow.
constexpr double kSlowShare = 0.9;

std::string hz(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f Hz", v);
  return b;
}

}  // namespace

std::string format_vehicle_rates(const std::map<std::uint16_t, std::size_t>& counts, double dt_s) {
  if (counts.size() < 2 || dt_s <= 0.0) return "";
  const auto rate = [&](std::size_t k) { return static_cast<double>(k) / dt_s; };
  std::string out = " (" + std::to_string(counts.size()) + " vehicles:";
  if (counts.size() <= kListedVehicles) {
    for (const auto& [id, k] : counts) out += " " + std::to_string(id) + " at " + hz(rate(k));
    return out + ")";
  }
  std::vector<std::pair<double, std::uint16_t>> by_rate;
  for (const auto& [id, k] : counts) by_rate.emplace_back(rate(k), id);
  std::sort(by_rate.begin(), by_rate.end());
  const double median = by_rate[by_rate.size() / 2].first;
  out += " slowest " + std::to_string(by_rate.front().second) + " at " + hz(by_rate.front().first) + ", median " + hz(median) +
         ", fastest " + std::to_string(by_rate.back().second) + " at " + hz(by_rate.back().first);
  std::string slow;
  std::size_t n_slow = 0;
  for (const auto& [r, id] : by_rate) {
    if (r >= kSlowShare * median) break;
    if (++n_slow <= kListedVehicles) slow += " " + std::to_string(id) + " at " + hz(r);
  }
  if (n_slow > 0) {
    out += "; " + std::to_string(n_slow) + " below " + std::to_string(static_cast<int>(kSlowShare * 100)) + " % of the median:" + slow + (n_slow > kListedVehicles ? " ..." : "");
  }
  return out + ")";
}

}  // namespace pogo::topic
