#include "pogo/sweep/sweep_report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "pogo/sim/convergence.hpp"

namespace pogo::cli {
namespace {

std::ofstream open_out(const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  out.precision(9);
  return out;
}

void close_out(std::ofstream& out, const std::filesystem::path& path) {
  out.close();
  if (!out) throw std::runtime_error("error writing " + path.string());
}

std::string pct(double x) {
  if (!std::isfinite(x)) return "n/a";
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << 100.0 * x << " %";
  return s.str();
}

std::string num(double x, int digits = 3) {
  if (!std::isfinite(x)) return "n/a";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << x;
  return s.str();
}

}  // namespace

Stats stats_of(const std::vector<double>& v) {
  Stats s;
  if (v.empty()) {
    s.mean = s.sd = s.min = s.max = std::numeric_limits<double>::quiet_NaN();
    return s;
  }
  s.min = v.front();
  s.max = v.front();
  double total = 0.0;
  for (double x : v) {
    total += x;
    s.min = std::min(s.min, x);
    s.max = std::max(s.max, x);
  }
  s.mean = total / static_cast<double>(v.size());
  double sq = 0.0;
  for (double x : v) sq += (x - s.mean) * (x - s.mean);
  s.sd = v.size() > 1 ? std::sqrt(sq / static_cast<double>(v.size() - 1)) : 0.0;
  return s;
}

std::vector<ValueSummary> summarize(const std::vector<sim::SweepRow>& rows, sim::Factor factor) {
  struct Bucket {
    double value = 0.0;
    std::vector<double> hs, hn, bs, bn, bc;
    int crashes = 0;
  };
  std::map<int, Bucket> by_index;
  for (const auto& r : rows) {
    if (r.factor != factor) continue;
    Bucket& b = by_index[r.value_index];
    b.value = r.value;
    // A crashed run stops early with its motors cut: its energy says nothing about the mode.
    if (r.result.crashed) {
      ++b.crashes;
      continue;
    }
    if (r.mode == sim::Mode::kHover) {
      b.hs.push_back(r.result.energy_sum_newton_s);
      b.hn.push_back(r.result.energy_norm_newton_s);
    } else {
      b.bs.push_back(r.result.energy_sum_newton_s);
      b.bn.push_back(r.result.energy_norm_newton_s);
      b.bc.push_back(r.result.bounces);
    }
  }
  std::vector<ValueSummary> out;
  for (const auto& [index, b] : by_index) {
    ValueSummary v;
    v.value = b.value;
    v.hover_sum = stats_of(b.hs);
    v.hover_norm = stats_of(b.hn);
    v.bounce_sum = stats_of(b.bs);
    v.bounce_norm = stats_of(b.bn);
    v.bounce_count_mean = stats_of(b.bc).mean;
    v.crashes = b.crashes;
    out.push_back(v);
  }
  return out;
}

void write_runs_csv(const std::filesystem::path& path, const std::vector<sim::SweepRow>& rows, sim::Factor factor) {
  std::ofstream out = open_out(path);
  out << "value,mode,run,energy_sum,energy_norm,bounces,touchdowns,crashed\n";
  for (const auto& r : rows) {
    if (r.factor != factor) continue;
    out << r.value << ',' << (r.mode == sim::Mode::kHover ? "hover" : "bounce") << ',' << r.run << ','
        << r.result.energy_sum_newton_s << ',' << r.result.energy_norm_newton_s << ',' << r.result.bounces << ','
        << r.result.touchdowns << ',' << (r.result.crashed ? 1 : 0) << "\n";
  }
  close_out(out, path);
}

void write_factor_table(const std::filesystem::path& path, const std::vector<ValueSummary>& values) {
  std::ofstream out = open_out(path);
  out << "value,hover_sum_mean,hover_sum_sd,hover_norm_mean,hover_norm_sd,"
         "bounce_sum_mean,bounce_sum_sd,bounce_norm_mean,bounce_norm_sd,bounces_mean,crashes\n";
  for (const auto& v : values) {
    out << v.value << ',' << v.hover_sum.mean << ',' << v.hover_sum.sd << ',' << v.hover_norm.mean << ','
        << v.hover_norm.sd << ',' << v.bounce_sum.mean << ',' << v.bounce_sum.sd << ',' << v.bounce_norm.mean << ','
        << v.bounce_norm.sd << ',' << v.bounce_count_mean << ',' << v.crashes << "\n";
  }
  close_out(out, path);
}

void write_summary(const std::filesystem::path& path, const SummaryInput& in) {
  std::ofstream out = open_out(path);
  out << "# PogoDrone planar study: bounce against hover\n\n"
      << "Produced by `" << in.command << "`: " << in.total_runs << " runs of 18 s at 1 ms (" << in.runs
      << " seeded runs per value and mode, contact model `" << in.contact << "`), " << num(in.wall_s, 1) << " s wall time on "
      << in.threads << " threads.\n\n"
      << "Energy is reported in both metrics: **eq. 7** is the paper's integral of the sum of rotor forces; "
         "**norm** is the integral of the Euclidean norm of the rotor-force vector, which the authors' simulator "
         "computes and plots. Saving = 1 - bounce / hover, on the means over the runs that did not crash "
         "(a crash stops the run and cuts the motors, so its energy says nothing about the mode); crashed runs "
         "are counted in their own column.\n\n"
      << "## Reference point (noise 0.02, k = 400 N/m, b = 1.0 N s/m, height 0.8 m)\n\n"
      << "| contact model | hover eq. 7 [N s] | bounce eq. 7 [N s] | saving eq. 7 | hover norm [N s] | bounce norm [N s] "
         "| saving norm | bounces per run | crashed runs |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : in.reference) {
    const auto& s = r.summary;
    out << "| " << r.contact << " | " << num(s.hover_sum.mean) << " ± " << num(s.hover_sum.sd) << " | "
        << num(s.bounce_sum.mean) << " ± " << num(s.bounce_sum.sd) << " | " << pct(s.saving_sum()) << " | "
        << num(s.hover_norm.mean) << " | " << num(s.bounce_norm.mean) << " | " << pct(s.saving_norm()) << " | "
        << num(s.bounce_count_mean, 1) << " | " << s.crashes << " |\n";
  }
  out << "\nThe paper reports a 12 % saving at this point (Fig. 5, two bounces).";
  for (const auto& r : in.reference) {
    out << " With the `" << r.contact << "` model the saving is " << pct(r.summary.saving_sum()) << " (eq. 7) and "
        << pct(r.summary.saving_norm()) << " (norm), " << (r.summary.saving_norm() > 0.12 ? "more" : "less")
        << " than the paper's figure.";
  }
  out << "\n\n## The two contact models\n\n"
      << "- `notebook` reproduces the authors' simulator: the spring force acts at the centre of mass along the "
         "noisy body axis, so contact produces no pivot torque and no friction; the force is never clamped, so the "
         "ground can pull; the damper rate is a finite difference against the last contact step; bottoming out at "
         "l_min reverses the vertical velocity with factor 0.2 without clamping the position; rotors have no upper "
         "limit; while descending the attitude still tracks the position law's setpoint and position control "
         "resumes at touchdown.\n"
      << "- `paper` is the model of the paper's section III: the foot is a pin that does not slip, the body turns "
         "about it with the parallel-axis inertia and the gravity moment (eq. 5), contact is unilateral (lift-off "
         "when the spring-damper or the ground would pull), events are located within the step, the ground-direction "
         "noise is drawn once per touchdown, the rotors are limited to [0, f_max] with attitude priority, and the BHC "
         "holds the vehicle level while descending and resumes position control at rebound, as the paper describes.\n\n";
  for (const auto& [factor, values] : in.factors) {
    out << "## " << sim::factor_name(factor) << " (" << sim::factor_unit(factor) << ")\n\n"
        << "![" << sim::factor_name(factor) << "](" << sim::factor_name(factor) << ".png)\n\n"
        << "| value | hover eq. 7 | bounce eq. 7 | saving eq. 7 | hover norm | bounce norm | saving norm | bounces | crashed |\n"
        << "|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& v : values) {
      out << "| " << v.value << " | " << num(v.hover_sum.mean) << " | " << num(v.bounce_sum.mean) << " | "
          << pct(v.saving_sum()) << " | " << num(v.hover_norm.mean) << " | " << num(v.bounce_norm.mean) << " | "
          << pct(v.saving_norm()) << " | " << num(v.bounce_count_mean, 1) << " | " << v.crashes << " |\n";
    }
    out << "\n";
  }
  if (!in.convergence.empty()) {
    out << "## Convergence (each mean energy at dt = " << in.dt_s << " s against the same sweep at dt/2)\n\n"
        << "Criterion: every energy within 0.1 % on halving dt. Both sweeps see the same noise (each rotor's factor "
           "is held over noise.rotor_interval_s); a large change is a discrete event that moved (a drop one step "
           "earlier or later, a bounce more or less in the run). Per value: `<factor>_convergence.csv`.\n\n"
        << "| factor | worst change | at value | values within 0.1 % |\n|---|---|---|---|\n";
    for (const auto& [factor, values] : in.convergence) {
      double worst = 0.0, at = 0.0;
      int within = 0;
      for (const auto& v : values) {
        if (v.worst() >= worst) {
          worst = v.worst();
          at = v.value;
        }
        if (v.worst() <= sim::kConvergedRelativeChange) ++within;
      }
      out << "| " << sim::factor_name(factor) << " | " << num(100.0 * worst, 2) << " % | " << at << " | " << within << " of "
          << values.size() << " |\n";
    }
    out << "\n";
  }
  close_out(out, path);
}

double ValueConvergence::worst() const { return std::max({hover_sum, hover_norm, bounce_sum, bounce_norm}); }

std::vector<ValueConvergence> compare_sweeps(const std::vector<ValueSummary>& at_dt, const std::vector<ValueSummary>& at_half_dt) {
  if (at_dt.size() != at_half_dt.size()) throw std::invalid_argument("compare_sweeps: the two sweeps have different values");
  const auto rel = sim::relative_change;
  std::vector<ValueConvergence> out;
  for (std::size_t i = 0; i < at_dt.size(); ++i) {
    const ValueSummary& a = at_dt[i];
    const ValueSummary& b = at_half_dt[i];
    if (a.value != b.value) throw std::invalid_argument("compare_sweeps: the two sweeps have different values");
    out.push_back(ValueConvergence{a.value, rel(a.hover_sum.mean, b.hover_sum.mean), rel(a.hover_norm.mean, b.hover_norm.mean),
                                   rel(a.bounce_sum.mean, b.bounce_sum.mean), rel(a.bounce_norm.mean, b.bounce_norm.mean)});
  }
  return out;
}

void write_convergence_table(const std::filesystem::path& path, const std::vector<ValueConvergence>& values) {
  std::ofstream out(path);
  out << "value,hover_sum_rel_change,hover_norm_rel_change,bounce_sum_rel_change,bounce_norm_rel_change\n";
  out << std::setprecision(10);
  for (const auto& v : values) {
    out << v.value << ',' << v.hover_sum << ',' << v.hover_norm << ',' << v.bounce_sum << ',' << v.bounce_norm << '\n';
  }
  close_out(out, path);
}

}  // namespace pogo::cli
