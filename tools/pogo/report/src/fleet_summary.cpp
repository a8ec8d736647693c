#include "pogo/report/fleet_summary.hpp"

#include <algorithm>
#include <cstdio>

namespace pogo::report {
namespace {

std::string printf_line(const char* format, auto... args) {
  char buf[512];
  const int n = std::snprintf(buf, sizeof buf, format, args...);
  return std::string(buf, static_cast<std::size_t>(std::clamp(n, 0, static_cast<int>(sizeof buf) - 1)));
}

struct Spread {
  double min = 0.0, max = 0.0, sum = 0.0;
  int n = 0;
  void add(double v) {
    min = n == 0 ? v : std::min(min, v);
    max = n == 0 ? v : std::max(max, v);
    sum += v;
    ++n;
  }
  double mean() const { return n > 0 ? sum / n : 0.0; }
};

}  // namespace

std::string format_fleet_summary(const std::vector<FleetRow>& rows) {
  std::string out = printf_line("%8s %8s %10s %10s %12s %10s %10s %10s  %s\n", "vehicle", "bounces", "saving 7", "saving J",
                                "hover RMS", "p50 [us]", "p99 [us]", "battery", "result");
  Spread saving_sum, saving_j, rms, p50, p99;
  int flew = 0;
  for (const FleetRow& r : rows) {
    if (!r.flown) {
      out += printf_line("%8d %8s %10s %10s %12s %10s %10s %10s  %s\n", r.vehicle, "-", "-", "-", "-", "-", "-", "-", r.failure.c_str());
      continue;
    }
    const FlightSummary& s = *r.flown;
    ++flew;
    saving_sum.add(100.0 * s.energy.saving_sum());
    saving_j.add(100.0 * s.energy.saving_j());
    rms.add(1000.0 * s.hover_rms_error_m);
    if (s.latency.samples > 0) {
      p50.add(s.latency.p50_us);
      p99.add(s.latency.p99_us);
    }
    const std::string battery = s.battery_end_v ? printf_line("%.2f V", *s.battery_end_v) : std::string("-");
    out += printf_line("%8d %8d %9.1f%% %9.1f%% %9.1f mm %10.0f %10.0f %10s  %s\n", r.vehicle, s.bounces, 100.0 * s.energy.saving_sum(),
                       100.0 * s.energy.saving_j(), 1000.0 * s.hover_rms_error_m, s.latency.p50_us, s.latency.p99_us, battery.c_str(),
                       "flown");
  }
  out += printf_line("fleet: %d of %zu vehicles flew the mission", flew, rows.size());
  if (flew > 0) {
    out += printf_line("; saving eq. 7 %.1f %% (%.1f .. %.1f), rotor power %.1f %% (%.1f .. %.1f); hover RMS worst %.1f mm", saving_sum.mean(),
                       saving_sum.min, saving_sum.max, saving_j.mean(), saving_j.min, saving_j.max, rms.max);
  }
  if (p50.n > 0) out += printf_line("; latency p50 %.0f .. %.0f us, worst p99 %.0f us", p50.min, p50.max, p99.max);
  return out + "\n";
}

}  // namespace pogo::report
