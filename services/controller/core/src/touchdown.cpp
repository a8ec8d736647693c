#include "pogo/controller/touchdown.hpp"

#include <algorithm>
#include <cmath>

#include "pogo/graph/stamps.hpp"

namespace pogo::controller {

namespace {

/// The first t >= 0 at which z + v t + a t^2 / 2 falls to h, for z > h; nullopt when it never does.
std::optional<double> first_fall_to(double z, double v, double a, double h) {
  const double gap = z - h;  // > 0
  if (std::abs(a) < 1e-12) {
    if (v >= 0.0) return std::nullopt;
    return gap / -v;
  }
  const double disc = v * v - 2.0 * a * gap;
  if (disc < 0.0) return std::nullopt;  // decelerating upwards or braking before the ground
  // The roots of (a/2) t^2 + v t + gap = 0; the product of the roots is 2 gap / a.
  const double q = -0.5 * (v + std::copysign(std::sqrt(disc), v == 0.0 ? 1.0 : v));
  double best = -1.0;
  for (const double t : {q / (0.5 * a), q != 0.0 ? gap / q : -1.0}) {
    if (t >= 0.0 && std::isfinite(t) && (best < 0.0 || t < best)) best = t;
  }
  if (best < 0.0) return std::nullopt;
  return best;
}

}  // namespace

void LastFlight::commanded(graph::StampNs at_ns, double thrust, double b3z) {
  if (then.size() < kMaxThrustSteps) {
    then.push_back({at_ns, thrust, b3z});
  } else {
    then.back() = {then.back().stamp_ns, thrust, b3z};
  }
}

std::optional<graph::StampNs> predicted_touchdown_ns(const LastFlight& last, graph::StampNs level_from_ns,
                                                     const SinkModel& m) {
  const double h = m.contact_height_m;
  if (last.z_m <= h) return last.stamp_ns;
  double z = last.z_m, v = last.vz_mps;
  graph::StampNs from = last.stamp_ns;
  double thrust = last.thrust_n, b3z = last.b3_z;
  // Each commanded thrust over its stretch, up to the safe level's start.
  for (std::size_t i = 0; i <= last.then.size(); ++i) {
    const graph::StampNs until = i < last.then.size() ? std::min(last.then[i].stamp_ns, level_from_ns) : level_from_ns;
    const double held_s = std::max(0.0, 1e-9 * static_cast<double>(graph::diff_ns(until, from)));
    const double a = thrust * b3z / m.mass_kg - m.gravity_mps2;
    if (const auto t = first_fall_to(z, v, a, h); t && *t <= held_s) return from + graph::to_ns(*t);
    z += v * held_s + 0.5 * a * held_s * held_s;
    v += a * held_s;
    from += graph::to_ns(held_s);
    if (z <= h) return from;  // rounding at the end of a stretch
    if (i < last.then.size()) {
      thrust = last.then[i].thrust_n;
      b3z = last.then[i].b3_z;
    }
    if (until >= level_from_ns) break;
  }
  const double a_level = m.level_thrust_n / m.mass_kg - m.gravity_mps2;
  const auto t = first_fall_to(z, v, a_level, h);
  if (!t) return std::nullopt;
  return from + graph::to_ns(*t);
}

}  // namespace pogo::controller
