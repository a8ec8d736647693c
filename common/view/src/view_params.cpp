#include "pogo/view/view_params.hpp"

#include <cmath>
#include <stdexcept>

namespace pogo::view {

void ViewParams::validate() const {
  if (!(stick_rest_length_m > 0.0 && stick_rest_length_m <= 1.0)) throw std::invalid_argument("stick_rest_length_m must be in (0, 1] m");
  if (!(stick_min_length_m > 0.0 && stick_min_length_m < stick_rest_length_m)) {
    throw std::invalid_argument("stick_min_length_m must be in (0, stick_rest_length_m)");
  }
  if (!(trail_s >= 0.0 && trail_s <= 60.0)) throw std::invalid_argument("trail_s must be in [0, 60] s");
  if (!(scene_rate_hz >= 0.1 && scene_rate_hz <= 1000.0)) throw std::invalid_argument("scene_rate_hz must be in [0.1, 1000] Hz");
  if (world_frame.empty()) throw std::invalid_argument("world_frame must not be empty");
}

ViewParams load_view_params(config::Section view) {
  ViewParams p;
  p.stick_rest_length_m = view.in_range("stick_rest_length_m", 0.001, 1.0);
  p.stick_min_length_m = view.in_range("stick_min_length_m", 0.0001, 1.0);
  if (p.stick_min_length_m >= p.stick_rest_length_m) view.fail("stick_min_length_m", "must be below stick_rest_length_m");
  p.trail_s = view.in_range("trail_s", 0.0, 60.0);
  p.scene_rate_hz = view.in_range("scene_rate_hz", 0.1, 1000.0);
  p.world_frame = view.word("world_frame");
  view.finish();
  return p;
}

}  // namespace pogo::view
