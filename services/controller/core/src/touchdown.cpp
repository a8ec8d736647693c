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

std::optional<graph::StampNs> predicted_touchdown_ns(const LastFlight& last, graph::StampNs level_from_ns,
                                                     const SinkModel& m) {
  const double h = m.contact_height_m;
  if (last.z_m <= h) return last.stamp_ns;
  const double held_s = std::max(0.0, 1e-9 * static_cast<double>(graph::diff_ns(level_from_ns, last.stamp_ns)));
  const double a_held = last.thrust_n * last.b3_z / m.mass_kg - m.gravity_mps2;
  if (const auto t = first_fall_to(last.z_m, last.vz_mps, a_held, h); t && *t <= held_s) {
    return last.stamp_ns + graph::to_ns(*t);
  }
  const double z = last.z_m + last.vz_mps * held_s + 0.5 * a_held * held_s * held_s;
  const double v = last.vz_mps + a_held * held_s;
  const graph::StampNs from = last.stamp_ns + graph::to_ns(held_s);
  if (z <= h) return from;  // rounding at the end of the first stretch
  const double a_level = m.level_thrust_n / m.mass_kg - m.gravity_mps2;
  const auto t = first_fall_to(z, v, a_level, h);
  if (!t) return std::nullopt;
  return from + graph::to_ns(*t);
}

}  // namespace pogo::controller
