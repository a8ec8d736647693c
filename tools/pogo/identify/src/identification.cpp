#include "pogo/identify/identification.hpp"

#include <algorithm>
#include <limits>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "pogo/identify/windows.hpp"

namespace pogo::identify {
namespace {

std::string fixed(double v, int digits) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(digits);
  o << v;
  return o.str();
}

// What the rotors' noise does to a pose, against what the mocap's own noise does: the noise is the force's
// multiplicative error held for noise.rotor_interval_s, so over a frame it moves the body by about
// sigma f/m sqrt(interval T) T / sqrt(3).
Statement rotor_noise_statement(const model::QuadParams& prior, double rms_m) {
  const double hover_n = prior.mass_kg * prior.gravity_mps2;
  const double frame_s = 1.0 / 60.0;
  const double per_frame_m = 0.02 * hover_n / prior.mass_kg * std::sqrt(prior.noise.rotor_interval_s * frame_s) *
                             frame_s / std::sqrt(3.0);
  return {"noise.rotor_sigma",
          "not identifiable from 60 Hz poses: a 2 % rotor noise moves the body about " + fixed(per_frame_m * 1e6, 1) +
              " um over a frame, against the fit's " + fixed(rms_m * 1e6, 0) +
              " um residual; an onboard accelerometer at its own rate would tell it"};
}

}  // namespace

Identification identify(const std::vector<FlightSeries>& series, const model::QuadParams& prior) {
  if (series.empty()) throw std::invalid_argument("identify: no flight");
  Identification out;
  const VerticalParams assumed = VerticalParams::of(prior);
  std::vector<FitFlight> flights;
  for (const FlightSeries& s : series) {
    FlightAccount a;
    a.name = s.name;
    a.poses = static_cast<int>(s.pose_t_s.size());
    a.commands = static_cast<int>(s.command_t_s.size());
    a.telemetry = static_cast<int>(s.telemetry_t_s.size());
    a.exposure_from_source = s.exposure_from_source;
    a.link_delay = estimate_link_delay(s);
    out.telemetry = out.telemetry && a.link_delay.has_value();
    FitFlight f;
    f.series = &s;
    f.input = make_thrust_input(s, a.link_delay ? a.link_delay->delay_s : 0.0);
    WindowOptions w;
    w.rest_length_m = prior.pogo.rest_length_m;
    w.weight_n = prior.mass_kg * prior.gravity_mps2 / prior.thrust_scale;
    f.windows = find_windows(s, f.input, w);
    a.windows = static_cast<int>(f.windows.size());
    a.bounces = static_cast<int>(std::count_if(f.windows.begin(), f.windows.end(), [](const Window& x) { return x.bounce; }));
    out.flights.push_back(a);
    flights.push_back(std::move(f));
  }
  // In stages, each from the last one's answer: the motors from the flight between bounces (a smooth problem), the
  // stick from the bounces with the motors held, then everything together, which gives the intervals.
  std::vector<FitFlight> between = flights;
  for (FitFlight& f : between) std::erase_if(f.windows, [](const Window& w) { return w.bounce; });
  VerticalParams start = assumed;
  const bool have_between = std::any_of(between.begin(), between.end(), [](const FitFlight& f) { return !f.windows.empty(); });
  if (have_between) {
    // The lag's valley is narrow and the fit cannot leave its bound at 0: it starts from several lags, the best kept.
    double best_rms = std::numeric_limits<double>::infinity();
    for (const double lag_s : {0.005, 0.02, 0.05, 0.1}) {
      VerticalParams from = assumed;
      from.motor_time_constant_s = lag_s;
      const FitResult r = fit_output_error(between, from, {true, true, true, false, false, false, false, false});
      if (r.rms_m < best_rms) {
        best_rms = r.rms_m;
        start = r.params;
      }
    }
  }
  const bool have_bounces = std::any_of(out.flights.begin(), out.flights.end(), [](const FlightAccount& f) { return f.bounces > 0; });
  if (have_bounces) start = fit_output_error(flights, start, {false, false, false, true, true, true, true, true}).params;
  std::array<bool, kQuantities> free{};
  free.fill(true);
  out.fit = fit_output_error(flights, start, free);
  // A quantity the last stage could not tell falls back to the assumed value, not to an earlier stage's.
  for (std::size_t q = 0; q < kQuantities; ++q) {
    Estimate& e = out.fit.estimates[q];
    if (!e.identifiable) e.value = get(assumed, static_cast<Quantity>(q));
  }

  if (!out.telemetry) {
    // The lag the fit found is the link's delay and the motors' lag together: neither alone.
    Estimate& tau = out.fit.estimates[static_cast<std::size_t>(Quantity::kMotorTimeConstant)];
    if (tau.identifiable) out.lag_with_link_s = tau.value;
    tau = {prior.motor_time_constant_s, std::nan(""), false, true,
           "without telemetry the radio link's delay cannot be told from the motors' lag"};
  }
  if (out.fit.hard_stops == 0) {
    for (Quantity q : {Quantity::kMinLength, Quantity::kStopRestitution}) {
      Estimate& e = out.fit.estimates[static_cast<std::size_t>(q)];
      e = {get(assumed, q), std::nan(""), false, true,
           "no bounce reached the hard stop: the travel is at least " +
               fixed((out.fit.params.pogo.rest_length_m - out.fit.min_length_reached_m) * 1e3, 1) + " mm"};
    }
  }
  for (std::size_t fi = 0; fi < flights.size(); ++fi) {
    const FlightSeries& s = *flights[fi].series;
    for (std::size_t wi = 0; wi < flights[fi].windows.size(); ++wi) {
      const Window& w = flights[fi].windows[wi];
      const VerticalTrace& tr = out.fit.traces[fi][wi];
      if (!w.bounce) continue;
      BounceAccount b;
      b.flight = fi;
      b.contact_t_s = w.contact_t_s;
      b.lowest_measured_m = b.lowest_simulated_m = 1e9;
      double sq = 0.0;
      for (std::size_t i = w.first; i < w.last; ++i) {
        const double zm = s.position_m[i].z();
        const double zs = tr.z_m[i - w.first];
        sq += (zs - zm) * (zs - zm);
        b.lowest_measured_m = std::min(b.lowest_measured_m, zm);
        b.lowest_simulated_m = std::min(b.lowest_simulated_m, zs);
        if (s.pose_t_s[i] < w.contact_t_s) {
          b.apex_before_m = std::max(b.apex_before_m, zm);
        } else {
          b.apex_after_measured_m = std::max(b.apex_after_measured_m, zm);
          b.apex_after_simulated_m = std::max(b.apex_after_simulated_m, zs);
        }
      }
      b.rms_m = std::sqrt(sq / static_cast<double>(w.last - w.first));
      b.hard_stop = tr.hard_stops > 0;
      out.bounces.push_back(b);
    }
  }
  out.not_identified.push_back(rotor_noise_statement(prior, out.fit.rms_m));
  out.not_identified.push_back({"noise.ground_sigma_rad",
                                "not estimated by this version: it needs each contact's sideways kick re-simulated in "
                                "the 3-D plant (the foot is pinned, so the kick is not the ground force's impulse)"});
  out.not_identified.push_back({"vehicle.rotor_drag_kgprad[x, y]",
                                "not identified: the vertical fit tells the drag along the body's z axis only"});
  return out;
}

}  // namespace pogo::identify
