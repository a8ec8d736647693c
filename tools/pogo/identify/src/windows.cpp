#include "pogo/identify/windows.hpp"

#include <algorithm>
#include <cmath>

namespace pogo::identify {
namespace {

constexpr double kContactAccelerationMps2 = 25.0;
constexpr double kContactBandM = 0.010;
constexpr double kStillMps = 0.05;
constexpr double kHeldFraction = 0.85;
constexpr int kHeldRun = 10;   // poses (1/6 s at 60 Hz) still with little thrust: held, not an apex
constexpr std::size_t kMinSamples = 8;
constexpr double kSupportMarginS = 0.5;

}  // namespace

std::vector<Window> find_windows(const FlightSeries& s, const ThrustInput& u, const WindowOptions& o) {
  const std::size_t n = s.pose_t_s.size();
  const auto z = [&](std::size_t i) { return s.position_m[i].z(); };
  // Held poses: a run of kHeldRun still poses under too little thrust to hover.
  std::vector<bool> held(n, false);
  {
    std::vector<bool> still(n, false);
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const double v = (z(i + 1) - z(i - 1)) / (s.pose_t_s[i + 1] - s.pose_t_s[i - 1]);
      still[i] = std::abs(v) < kStillMps && u.at(s.pose_t_s[i]) < kHeldFraction * o.weight_n;
    }
    std::size_t run_start = 0;
    for (std::size_t i = 0; i <= n; ++i) {
      if (i < n && still[i]) continue;
      if (i - run_start >= static_cast<std::size_t>(kHeldRun)) std::fill(held.begin() + static_cast<long>(run_start), held.begin() + static_cast<long>(i), true);
      run_start = i + 1;
    }
    // Taking off from a stand or the floor and settling on one are left out too: the support is not in the model.
    std::vector<bool> near = held;
    for (std::size_t k = 0; k < n; ++k) {
      if (!held[k] || (k > 0 && held[k - 1] && k + 1 < n && held[k + 1])) continue;
      for (std::size_t q = 0; q < n; ++q) {
        if (std::abs(s.pose_t_s[q] - s.pose_t_s[k]) < kSupportMarginS) near[q] = true;
      }
    }
    held = near;
  }
  // Contacts: poses near the floor where the height turns up far harder than flight can.
  std::vector<double> contacts;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h1 = s.pose_t_s[i] - s.pose_t_s[i - 1];
    const double h2 = s.pose_t_s[i + 1] - s.pose_t_s[i];
    if (held[i] || h1 <= 0.0 || h2 <= 0.0 || h1 > o.max_gap_s || h2 > o.max_gap_s) continue;
    const double accel = 2.0 * ((z(i + 1) - z(i)) / h2 - (z(i) - z(i - 1)) / h1) / (h1 + h2);
    const bool low = z(i) < o.rest_length_m + kContactBandM;
    if (!low || accel < kContactAccelerationMps2) continue;
    // One contact may turn two poses: keep the lower.
    if (!contacts.empty() && s.pose_t_s[i] - contacts.back() < 0.06) {
      const auto prev = static_cast<std::size_t>(std::lower_bound(s.pose_t_s.begin(), s.pose_t_s.end(), contacts.back()) - s.pose_t_s.begin());
      if (z(i) < z(prev)) contacts.back() = s.pose_t_s[i];
      continue;
    }
    contacts.push_back(s.pose_t_s[i]);
  }
  // Airborne runs: consecutive unheld poses without a gap.
  std::vector<Window> out;
  const auto cut = [&](std::size_t a, std::size_t b, bool bounce, double at) {
    if (b > a && b - a >= kMinSamples) out.push_back({a, b, bounce, at});
  };
  const auto index_at = [&](double t) {
    return static_cast<std::size_t>(std::lower_bound(s.pose_t_s.begin(), s.pose_t_s.end(), t) - s.pose_t_s.begin());
  };
  std::size_t i = 0;
  while (i < n) {
    if (held[i]) {
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < n && !held[j] && s.pose_t_s[j] - s.pose_t_s[j - 1] <= o.max_gap_s) ++j;
    // The run [i, j): bounce pieces, and flight pieces between them.
    const double t0 = s.pose_t_s[i];
    const double t1 = s.pose_t_s[j - 1];
    std::vector<double> here;
    for (double c : contacts) {
      if (c - t0 > 0.1 && t1 - c > 0.1) here.push_back(c);  // room for the arcs on both sides
    }
    double flight_from = t0;
    for (std::size_t k = 0; k < here.size(); ++k) {
      const double lo = std::max({here[k] - o.half_bounce_s, k > 0 ? 0.5 * (here[k - 1] + here[k]) : t0, flight_from});
      const double hi = std::min(here[k] + o.half_bounce_s, k + 1 < here.size() ? 0.5 * (here[k] + here[k + 1]) : t1 + 1e-9);
      // The flight before this bounce's piece, in equal parts of at most max_flight_s.
      const double gap = lo - flight_from;
      if (gap > 0.1) {
        const int parts = static_cast<int>(std::ceil(gap / o.max_flight_s));
        for (int p = 0; p < parts; ++p) {
          cut(index_at(flight_from + gap * p / parts), index_at(flight_from + gap * (p + 1) / parts), false, 0.0);
        }
      }
      cut(index_at(lo), index_at(hi), true, here[k]);
      flight_from = hi;
    }
    const double gap = t1 - flight_from;
    if (gap > 0.1) {
      const int parts = static_cast<int>(std::ceil(gap / o.max_flight_s));
      for (int p = 0; p < parts; ++p) {
        cut(index_at(flight_from + gap * p / parts), p + 1 == parts ? j : index_at(flight_from + gap * (p + 1) / parts), false, 0.0);
      }
    }
    i = j;
  }
  return out;
}

}  // namespace pogo::identify
