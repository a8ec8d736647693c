#include "pogo/identify/output_error_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unsupported/Eigen/LevenbergMarquardt>

namespace pogo::identify {
namespace {

constexpr std::array<QuantityInfo, kQuantities> kInfo{{
    {"vehicle.thrust_scale", "", 1.0, 0.5, 2.0},
    {"vehicle.motor_time_constant_s", "s", 0.065, 0.0, 0.5},
    {"vehicle.rotor_drag_kgprad", "kg/rad", 1.0e-6, -1.0e-4, 1.0e-4},  // below 0 allowed: an interval about 0 is honest
    {"pogo.spring_k_npm", "N/m", 400.0, 10.0, 1.0e5},
    {"pogo.damping_nspm", "N s/m", 1.0, 0.0, 100.0},
    {"pogo.rest_length_m", "m", 0.01, 0.002, 0.5},
    {"pogo.min_length_m", "m", 0.01, 0.0005, 0.5},
    {"pogo.stop_restitution", "", 0.5, 0.0, 1.0},
}};

constexpr double kIdentifiableShare = 0.25;  // interval half-width against the quantity's scale

// b3 . e3 between poses, linearly.
UpCosine up_of(const FlightSeries& s) {
  return [&s](double t) {
    const auto& ts = s.pose_t_s;
    const auto it = std::upper_bound(ts.begin(), ts.end(), t);
    if (it == ts.begin()) return s.up_cosine.front();
    if (it == ts.end()) return s.up_cosine.back();
    const auto i = static_cast<std::size_t>(it - ts.begin());
    const double a = (t - ts[i - 1]) / (ts[i] - ts[i - 1]);
    return (1.0 - a) * s.up_cosine[i - 1] + a * s.up_cosine[i];
  };
}

// Height and rate at a window's first pose from a line through its first poses.
VerticalState line_start(const FlightSeries& s, const Window& w) {
  const std::size_t count = std::min<std::size_t>(5, w.last - w.first);
  const double n = static_cast<double>(count);
  double st = 0, sz = 0, stt = 0, stz = 0;
  const double t0 = s.pose_t_s[w.first];
  for (std::size_t i = w.first; i < w.first + count; ++i) {
    const double t = s.pose_t_s[i] - t0;
    st += t;
    sz += s.position_m[i].z();
    stt += t * t;
    stz += t * s.position_m[i].z();
  }
  const double den = n * stt - st * st;
  const double v = den > 0 ? (n * stz - st * sz) / den : 0.0;
  return {(sz - v * st) / n, v, -1.0};
}

// A window's start (height and rate at its first pose) enters its heights almost linearly (exactly so until the
// contact), so for given quantities it is solved for inside each evaluation by Gauss-Newton steps from the last
// answer (variable projection): the fit's unknowns are then the quantities alone, its cost linear in the windows, and
// its Jacobian the total derivative, whose intervals are those of the quantities with every start free.
struct WindowFit {
  VerticalState start;
  VerticalTrace trace;
};

struct Layout {
  std::vector<Quantity> free;                                // the fitted quantities: x
  std::vector<std::pair<std::size_t, std::size_t>> windows;  // (flight, window) of each piece
  std::vector<int> row_of_window;                            // first residual row of each piece
  int rows = 0;
};

class Problem : public Eigen::DenseFunctor<double> {
 public:
  Problem(const std::vector<FitFlight>& flights, const VerticalParams& prior, Layout layout, std::vector<VerticalState> starts)
      : Eigen::DenseFunctor<double>(static_cast<int>(layout.free.size()), layout.rows),
        flights_(flights), prior_(prior), layout_(std::move(layout)), starts_(std::move(starts)) {
    for (const FitFlight& f : flights_) ups_.push_back(up_of(*f.series));
    for (const auto& [fi, wi] : layout_.windows) {
      const Window& w = flights_[fi].windows[wi];
      samples_.emplace_back(flights_[fi].series->pose_t_s.begin() + static_cast<long>(w.first),
                            flights_[fi].series->pose_t_s.begin() + static_cast<long>(w.last));
    }
  }

  VerticalParams params_of(const Eigen::VectorXd& x) const {
    if (!x.allFinite()) throw std::runtime_error("identify: the fit diverged (a non-finite step)");
    VerticalParams p = prior_;
    for (std::size_t i = 0; i < layout_.free.size(); ++i) {
      const QuantityInfo& q = info(layout_.free[i]);
      set(p, layout_.free[i], std::clamp(x[static_cast<long>(i)] * q.scale, q.lower, q.upper));
    }
    // Keep the stick's lengths ordered while the fit explores.
    p.pogo.min_length_m = std::min(p.pogo.min_length_m, p.pogo.rest_length_m - 1e-4);
    return p;
  }

  /// Window k at these quantities, its start solved from `from` by `steps` Gauss-Newton steps.
  WindowFit fit_window(const VerticalParams& p, std::size_t k, VerticalState from, int steps) const {
    const auto [fi, wi] = layout_.windows[k];
    const std::vector<double>& ts = samples_[k];
    const auto run = [&](const VerticalState& x) { return simulate_vertical(p, flights_[fi].input, ups_[fi], ts.front(), x, ts); };
    WindowFit out{from, run(from)};
    for (int it = 0; it < steps; ++it) {
      const Eigen::VectorXd r0 = residuals(k, out.trace);
      VerticalState dz = out.start;
      dz.z_m += 1e-6;
      VerticalState dv = out.start;
      dv.v_mps += 1e-6;
      Eigen::MatrixXd j(r0.size(), 2);
      j.col(0) = (residuals(k, run(dz)) - r0) / 1e-6;
      j.col(1) = (residuals(k, run(dv)) - r0) / 1e-6;
      const Eigen::Vector2d step = j.colPivHouseholderQr().solve(-r0);
      if (!step.allFinite()) break;
      VerticalState next = out.start;
      next.z_m += step[0];
      next.v_mps += step[1];
      VerticalTrace tr = run(next);
      if (residuals(k, tr).squaredNorm() >= r0.squaredNorm()) break;  // no better: keep what we have
      out = {next, std::move(tr)};
    }
    return out;
  }

  Eigen::VectorXd residuals(std::size_t k, const VerticalTrace& tr) const {
    const auto [fi, wi] = layout_.windows[k];
    const Window& w = flights_[fi].windows[wi];
    Eigen::VectorXd r(static_cast<long>(tr.z_m.size()));
    for (std::size_t i = 0; i < tr.z_m.size(); ++i) r[static_cast<long>(i)] = tr.z_m[i] - flights_[fi].series->position_m[w.first + i].z();
    return r;
  }

  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& f) const {
    const VerticalParams p = params_of(x);
    for (std::size_t k = 0; k < layout_.windows.size(); ++k) {
      WindowFit w = fit_window(p, k, starts_[k], 1);
      f.segment(layout_.row_of_window[k], static_cast<long>(samples_[k].size())) = residuals(k, w.trace);
      starts_[k] = w.start;  // the next evaluation starts here
    }
    return 0;
  }

  // The Jacobian of the projected residuals (Kaufman's variable projection): each window's partial derivatives in the
  // quantities, at its solved start, with their part along the start's own two directions taken out.
  int df(const Eigen::VectorXd& x, Eigen::MatrixXd& jac) const {
    jac.resize(values(), inputs());
    Eigen::VectorXd f0(values());
    (*this)(x, f0);
    const VerticalParams p = params_of(x);
    std::vector<VerticalParams> moved;
    std::vector<double> steps;
    for (long i = 0; i < inputs(); ++i) {
      Eigen::VectorXd xp = x;
      steps.push_back(1e-6 * std::max(1.0, std::abs(x[i])));
      xp[i] += steps.back();
      moved.push_back(params_of(xp));
    }
    for (std::size_t k = 0; k < layout_.windows.size(); ++k) {
      const auto [fi, wi] = layout_.windows[k];
      const std::vector<double>& ts = samples_[k];
      const long rows = static_cast<long>(ts.size());
      const long row = layout_.row_of_window[k];
      const auto run = [&](const VerticalParams& q, const VerticalState& from) {
        return residuals(k, simulate_vertical(q, flights_[fi].input, ups_[fi], ts.front(), from, ts));
      };
      const Eigen::VectorXd r0 = f0.segment(row, rows);
      Eigen::MatrixXd js(rows, 2);
      VerticalState dz = starts_[k];
      dz.z_m += 1e-6;
      VerticalState dv = starts_[k];
      dv.v_mps += 1e-6;
      js.col(0) = (run(p, dz) - r0) / 1e-6;
      js.col(1) = (run(p, dv) - r0) / 1e-6;
      Eigen::MatrixXd jq(rows, inputs());
      for (long i = 0; i < inputs(); ++i) jq.col(i) = (run(moved[static_cast<std::size_t>(i)], starts_[k]) - r0) / steps[static_cast<std::size_t>(i)];
      const Eigen::MatrixXd along = js * js.colPivHouseholderQr().solve(jq);
      jac.middleRows(row, rows) = jq - along;
    }
    return 0;
  }

  const std::vector<VerticalState>& starts() const { return starts_; }

 private:
  const std::vector<FitFlight>& flights_;
  VerticalParams prior_;
  Layout layout_;
  mutable std::vector<VerticalState> starts_;
  std::vector<UpCosine> ups_;
  std::vector<std::vector<double>> samples_;
};

struct Solved {
  Eigen::VectorXd x;
  Eigen::VectorXd residuals;
  Eigen::MatrixXd jacobian;
  int iterations = 0;
};

Solved solve(const Problem& problem, Eigen::VectorXd x) {
  Solved s;
  if (x.size() > 0) {
    Eigen::LevenbergMarquardt<Problem> lm(const_cast<Problem&>(problem));
    lm.setMaxfev(200);
    lm.setXtol(1e-8);
    lm.setFtol(1e-10);
    lm.minimize(x);
    s.iterations = static_cast<int>(lm.iterations());
  }
  s.x = x;
  s.residuals.resize(problem.values());
  problem(x, s.residuals);
  if (x.size() > 0) problem.df(x, s.jacobian);
  return s;
}

}  // namespace

const QuantityInfo& info(Quantity q) { return kInfo[static_cast<std::size_t>(q)]; }

double get(const VerticalParams& p, Quantity q) {
  switch (q) {
    case Quantity::kThrustScale: return p.thrust_scale;
    case Quantity::kMotorTimeConstant: return p.motor_time_constant_s;
    case Quantity::kDragZ: return p.drag_z_kgprad;
    case Quantity::kSpringK: return p.pogo.spring_k_npm;
    case Quantity::kDamping: return p.pogo.damping_nspm;
    case Quantity::kRestLength: return p.pogo.rest_length_m;
    case Quantity::kMinLength: return p.pogo.min_length_m;
    case Quantity::kStopRestitution: return p.pogo.stop_restitution;
  }
  return 0.0;
}

void set(VerticalParams& p, Quantity q, double value) {
  switch (q) {
    case Quantity::kThrustScale: p.thrust_scale = value; break;
    case Quantity::kMotorTimeConstant: p.motor_time_constant_s = value; break;
    case Quantity::kDragZ: p.drag_z_kgprad = value; break;
    case Quantity::kSpringK: p.pogo.spring_k_npm = value; break;
    case Quantity::kDamping: p.pogo.damping_nspm = value; break;
    case Quantity::kRestLength: p.pogo.rest_length_m = value; break;
    case Quantity::kMinLength: p.pogo.min_length_m = value; break;
    case Quantity::kStopRestitution: p.pogo.stop_restitution = value; break;
  }
}

double t95(int dof) {
  static constexpr std::array<double, 30> kTable{12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                                 2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                                                 2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof < 1) return std::numeric_limits<double>::infinity();
  if (dof <= 30) return kTable[static_cast<std::size_t>(dof - 1)];
  return 1.96 + 2.4 / dof;  // within 0.3 % of the quantile above 30
}

FitResult fit_output_error(const std::vector<FitFlight>& flights, const VerticalParams& prior,
                           const std::array<bool, kQuantities>& free) {
  prior.validate();
  Layout base;
  for (std::size_t fi = 0; fi < flights.size(); ++fi) {
    for (std::size_t wi = 0; wi < flights[fi].windows.size(); ++wi) {
      base.windows.emplace_back(fi, wi);
      base.row_of_window.push_back(base.rows);
      base.rows += static_cast<int>(flights[fi].windows[wi].last - flights[fi].windows[wi].first);
    }
  }
  if (base.windows.empty()) throw std::invalid_argument("identify: no airborne piece to fit in any flight");

  FitResult result;
  std::array<bool, kQuantities> fitting = free;
  std::array<std::string, kQuantities> reasons{};
  VerticalParams current = prior;
  std::vector<VerticalState> starts;
  for (const auto& [fi, wi] : base.windows) starts.push_back(line_start(*flights[fi].series, flights[fi].windows[wi]));
  {
    // Starts for the assumed quantities first, solved more thoroughly than each evaluation does.
    const Problem settle(flights, current, base, starts);
    for (std::size_t k = 0; k < starts.size(); ++k) starts[k] = settle.fit_window(current, k, starts[k], 6).start;
  }

  for (int round = 0; round < 4; ++round) {
    Layout layout = base;
    for (std::size_t q = 0; q < kQuantities; ++q) {
      if (fitting[q]) layout.free.push_back(static_cast<Quantity>(q));
    }
    const Problem problem(flights, current, layout, starts);
    Eigen::VectorXd x(problem.inputs());
    for (std::size_t i = 0; i < layout.free.size(); ++i) x[static_cast<long>(i)] = get(current, layout.free[i]) / info(layout.free[i]).scale;
    const Solved s = solve(problem, x);
    current = problem.params_of(s.x);
    starts = problem.starts();
    result.iterations += s.iterations;
    const long n = s.x.size();
    const long m = s.residuals.size();
    result.rms_m = std::sqrt(s.residuals.squaredNorm() / static_cast<double>(std::max<long>(1, m)));
    result.residuals = static_cast<int>(m);
    if (n == 0) break;
    // Intervals: the plain one (residual variance, each window's start counted as two degrees of freedom used) and the
    // sandwich clustered by window; the wider of the two.
    const Eigen::MatrixXd bread = s.jacobian.transpose() * s.jacobian;
    const Eigen::MatrixXd inv = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(bread).pseudoInverse();
    const long used = n + 2 * static_cast<long>(layout.windows.size());
    const double sigma2 = s.residuals.squaredNorm() / static_cast<double>(std::max<long>(1, m - used));
    Eigen::MatrixXd meat = Eigen::MatrixXd::Zero(n, n);
    for (std::size_t k = 0; k < layout.windows.size(); ++k) {
      const Window& w = flights[layout.windows[k].first].windows[layout.windows[k].second];
      const long rows = static_cast<long>(w.last - w.first);
      const Eigen::VectorXd score = s.jacobian.middleRows(layout.row_of_window[k], rows).transpose() *
                                    s.residuals.segment(layout.row_of_window[k], rows);
      meat += score * score.transpose();
    }
    const double clusters = static_cast<double>(layout.windows.size());
    const Eigen::MatrixXd robust = inv * meat * inv * (clusters / std::max(1.0, clusters - 1.0));
    const double t = t95(static_cast<int>(layout.windows.size()) - 1);
    bool dropped = false;
    for (long i = 0; i < n; ++i) {
      const Quantity q = layout.free[static_cast<std::size_t>(i)];
      const QuantityInfo& qi = info(q);
      const double var = std::max(sigma2 * inv(i, i), robust(i, i));
      const double half = t * std::sqrt(std::max(var, 0.0)) * qi.scale;
      const double value = get(current, q);
      Estimate& e = result.estimates[static_cast<std::size_t>(q)];
      e = {value, half, true, true, ""};
      const bool moved = s.jacobian.col(i).norm() > 1e-9 * std::sqrt(static_cast<double>(m));
      const bool at_bound = value <= qi.lower + 1e-9 * qi.scale || value >= qi.upper - 1e-9 * qi.scale;
      if (!moved) {
        e.reason = "nothing in the flights depends on it";
      } else if (at_bound) {
        e.reason = "the fit ran to its bound (" + std::to_string(value) + ")";
      } else if (!(half < kIdentifiableShare * qi.scale)) {
        e.reason = "its 95 % interval is wider than a quarter of its scale";
      }
      if (!e.reason.empty()) {
        fitting[static_cast<std::size_t>(q)] = false;
        reasons[static_cast<std::size_t>(q)] = e.reason;
        set(current, q, get(prior, q));
        dropped = true;
      }
    }
    if (!dropped) break;
  }

  // Re-simulate at the result, for the report; the stop's quantities need a bounce that reached it.
  result.params = current;
  result.windows = static_cast<int>(base.windows.size());
  result.traces.resize(flights.size());
  result.starts.resize(flights.size());
  result.first_pose.resize(flights.size());
  result.min_length_reached_m = current.pogo.rest_length_m;
  const Problem final_problem(flights, current, base, starts);
  for (std::size_t k = 0; k < base.windows.size(); ++k) {
    const auto [fi, wi] = base.windows[k];
    const Window& w = flights[fi].windows[wi];
    WindowFit fitted = final_problem.fit_window(current, k, starts[k], 2);
    result.hard_stops += fitted.trace.hard_stops;
    result.bounce_windows += w.bounce ? 1 : 0;
    result.min_length_reached_m = std::min(result.min_length_reached_m, fitted.trace.min_length_reached_m);
    result.traces[fi].push_back(std::move(fitted.trace));
    result.starts[fi].push_back(fitted.start);
    result.first_pose[fi].push_back(w.first);
  }
  for (std::size_t q = 0; q < kQuantities; ++q) {
    Estimate& e = result.estimates[q];
    if (!free[q]) {
      e = {get(prior, static_cast<Quantity>(q)), std::numeric_limits<double>::quiet_NaN(), false, false, "not asked for"};
    } else if (!fitting[q]) {
      e.value = get(prior, static_cast<Quantity>(q));
      e.half_width_95 = std::numeric_limits<double>::quiet_NaN();
      e.identifiable = false;
      e.reason = reasons[q];
    }
  }
  return result;
}

}  // namespace pogo::identify
