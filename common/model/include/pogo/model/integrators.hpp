#pragma once
// Fixed-step integrators and in-step event location shared by the hybrid plants.

#include "pogo/model/params.hpp"

namespace pogo::model {

/// One step of size h from x for dx/dt = f(x) (autonomous: inputs are held over the step).
template <class V, class F>
V integrate(Integrator method, const V& x, double h, F&& f) {
  if (method == Integrator::kEuler) return V(x + h * f(x));
  const V k1 = f(x);
  const V k2 = f(V(x + 0.5 * h * k1));
  const V k3 = f(V(x + 0.5 * h * k2));
  const V k4 = f(V(x + h * k3));
  return V(x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
}

/// Given that the event function g is positive at the start of a step and <= 0 at its end, finds
/// by bisection the fraction a of the step at which it first becomes <= 0. `at(a)` returns g of
/// the state reached by integrating a fraction a of the step. The result is on the far side of the
/// crossing (g(a) <= 0) within 2^-40 of a step, so the transition that follows sees the event as
/// having happened; at 1 ms steps that is about a picosecond.
template <class G>
double locate_crossing(G&& at) {
  double lo = 0.0;
  double hi = 1.0;
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (at(mid) > 0.0) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return hi;
}

/// Which event happens first within a step: each g_i that is positive at `start` and <= 0 at `end`
/// is located with locate_crossing(), using `reach(a)` to integrate a fraction a of the step.
/// Returns the index of the earliest event (-1 for none) and its fraction of the step.
struct Crossing {
  int event = -1;
  double fraction = 1.0;
};

template <class V, class Reach, class... G>
Crossing earliest_crossing(const V& start, const V& end, Reach&& reach, G&&... g) {
  Crossing first;
  int index = 0;
  const auto consider = [&](auto&& fn) {
    if (fn(start) > 0.0 && fn(end) <= 0.0) {
      const double a = locate_crossing([&](double f) { return fn(reach(f)); });
      if (first.event < 0 || a < first.fraction) first = Crossing{index, a};
    }
    ++index;
  };
  (consider(g), ...);
  return first;
}

}  // namespace pogo::model
