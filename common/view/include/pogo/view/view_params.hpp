#pragma once
// What the 3-D view draws of a vehicle that the graph's samples do not say: the pogo stick's geometry (as the
// controller's bhc section and the plant file give it) and how long a trail to keep. Read from a `view:` section
// (the live view's and the recorder's YAML); every key is required, errors name file and key.

#include <string>

#include "pogo/config/param_file.hpp"

namespace pogo::view {

struct ViewParams {
  double stick_rest_length_m = 0.01788;  ///< centre of mass to foot with the spring free (the paper's spring length)
  double stick_min_length_m = 0.004;     ///< the same at the plunger's stop
  double trail_s = 3.0;                  ///< each vehicle's trail shows its last this many seconds (by state stamps)
  /// Each vehicle's scene is drawn at most this often (by state stamps; its frame moves it with every state): the
  /// scene with its trail is some kilobytes, a fleet's at 60 Hz would be most of a recording or a client's link.
  double scene_rate_hz = 30.0;
  std::string world_frame = "world";     ///< the mocap's frame, the parent of every vehicle's
  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

ViewParams load_view_params(config::Section view);

}  // namespace pogo::view
