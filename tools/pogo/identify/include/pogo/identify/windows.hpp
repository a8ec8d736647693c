#pragma once
// The flight cut into the pieces the fit re-simulates, each from a state of its own: one piece around each bounce
// (from the midpoint to the neighbouring bounce, at most `half_bounce_s` each side) and the airborne time between them
// in pieces of at most `max_flight_s`. Times when the vehicle is held (on the floor or its stand: still, with less
// thrust than its weight asks for) and times without poses are left out, so a piece never starts in contact.

#include <cstddef>
#include <vector>

#include "pogo/identify/flight_series.hpp"
#include "pogo/identify/thrust_input.hpp"

namespace pogo::identify {

struct Window {
  std::size_t first = 0;  ///< pose index of its first sample
  std::size_t last = 0;   ///< one past its last
  bool bounce = false;    ///< holds a contact with the floor
  double contact_t_s = 0.0;  ///< the bounce's lowest pose (bounce windows)
};

struct WindowOptions {
  double rest_length_m = 0.018;  ///< the stick's rest length as assumed, for telling contacts from flight
  double weight_n = 0.32;        ///< m g / thrust scale, as assumed: a vehicle with less than 0.85 of it and still is held
  double half_bounce_s = 0.3;
  double max_flight_s = 0.6;
  double max_gap_s = 0.05;       ///< a longer gap between poses ends a piece
};

/// The pieces of one flight, in time order; the bounces are found from the poses alone: a pose within 10 mm of the
/// rest length above the floor where the height's second difference exceeds 25 m/s^2 (a stick on the floor; free
/// flight gets nowhere near it).
std::vector<Window> find_windows(const FlightSeries& s, const ThrustInput& u, const WindowOptions& options);

}  // namespace pogo::identify
