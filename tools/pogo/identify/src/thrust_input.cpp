#include "pogo/identify/thrust_input.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace pogo::identify {
namespace {

// Index of the command in force at t (commands taken `delay` after their stamp); -1 before the first.
long in_force(const std::vector<double>& t_s, double t, double delay) {
  const auto it = std::upper_bound(t_s.begin(), t_s.end(), t - delay);
  return static_cast<long>(it - t_s.begin()) - 1;
}

double median(std::vector<double> v) {
  const auto mid = v.begin() + static_cast<long>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

std::optional<LinkDelay> estimate_link_delay(const FlightSeries& s) {
  if (!s.has_telemetry()) return std::nullopt;
  std::vector<LinkDelay> grid;
  for (int step = 0; step <= 240; ++step) {
    const double d = 0.25e-3 * step;
    double sq = 0.0;
    int n = 0;
    int changes = 0;
    long previous = -2;
    for (std::size_t j = 0; j < s.telemetry_t_s.size(); ++j) {
      const long k = in_force(s.command_t_s, s.telemetry_t_s[j], d);
      if (k < 0) continue;
      const double e = s.base_n[j] - s.command_thrust_n[static_cast<std::size_t>(k)];
      sq += e * e;
      ++n;
      if (previous >= 0 && k != previous) ++changes;
      previous = k;
    }
    grid.push_back({d, n > 0 ? std::sqrt(sq / n) : std::numeric_limits<double>::infinity(), changes});
  }
  const auto best = std::min_element(grid.begin(), grid.end(), [](const LinkDelay& a, const LinkDelay& b) { return a.rms_n < b.rms_n; });
  if (!std::isfinite(best->rms_n) || best->changes < 10) return std::nullopt;
  // Telemetry sees the commands at a few phases only, so a range of delays explains it equally: its middle.
  const double tie = best->rms_n * 1.001 + 1e-9;
  auto lo = best;
  auto hi = best;
  while (lo != grid.begin() && std::prev(lo)->rms_n <= tie) --lo;
  while (std::next(hi) != grid.end() && std::next(hi)->rms_n <= tie) ++hi;
  LinkDelay out = *best;
  out.delay_s = 0.5 * (lo->delay_s + hi->delay_s);
  return out;
}

ThrustInput::ThrustInput(std::vector<double> t_s, std::vector<double> force_n, double delay_s)
    : t_s_(std::move(t_s)), force_n_(std::move(force_n)), delay_s_(delay_s) {
  if (t_s_.size() != force_n_.size()) throw std::invalid_argument("ThrustInput: one force per command time");
  if (!std::is_sorted(t_s_.begin(), t_s_.end())) throw std::invalid_argument("ThrustInput: command times must ascend");
  if (!(delay_s_ >= 0.0) || !std::isfinite(delay_s_)) throw std::invalid_argument("ThrustInput: delay_s must be finite, >= 0");
}

double ThrustInput::at(double t) const {
  const long k = in_force(t_s_, t, delay_s_);
  return k < 0 ? 0.0 : force_n_[static_cast<std::size_t>(k)];
}

double ThrustInput::next_change_after(double t) const {
  auto it = std::upper_bound(t_s_.begin(), t_s_.end(), t - delay_s_);
  while (it != t_s_.end() && *it + delay_s_ <= t) ++it;  // t - d rounded below a stamp that t_k + d rounds up to
  return it == t_s_.end() ? std::numeric_limits<double>::infinity() : *it + delay_s_;
}

ThrustInput make_thrust_input(const FlightSeries& s, double delay_s) {
  std::vector<double> force = s.command_thrust_n;
  std::vector<std::vector<double>> seen(force.size());
  for (std::size_t j = 0; j < s.telemetry_t_s.size(); ++j) {
    const long k = in_force(s.command_t_s, s.telemetry_t_s[j], delay_s);
    if (k >= 0) seen[static_cast<std::size_t>(k)].push_back(s.motor_sum_n[j]);
  }
  for (std::size_t k = 0; k < force.size(); ++k) {
    if (!seen[k].empty()) force[k] = median(seen[k]);
  }
  return ThrustInput(s.command_t_s, std::move(force), delay_s);
}

}  // namespace pogo::identify
