#pragma once
// The graph's samples as the 3-D view draws them: raw CDR samples of pogo/state, pogo/goal and pogo/log, as the type-free live
// view and recorder take them, decoded and handed to a view::SceneBuilder. What it cannot decode (bytes that are no
// sample of the type, a non-finite number, a quaternion off unit norm) is counted, never drawn.

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "pogo/view/scene.hpp"

namespace pogo::dds {

class ViewFeed {
 public:
  explicit ViewFeed(view::ViewParams params) : builder_(std::move(params)) {}

  /// The derived messages a sample of `topic` gives: a state its vehicle's transform and scene; a log line its Log; a
  /// goal none (it is drawn with the vehicle's next state); any other topic none.
  std::vector<view::ViewMessage> on_sample(std::string_view topic, std::span<const std::uint8_t> cdr);
  /// Whether a topic feeds the view (its samples are worth handing to on_sample).
  static bool feeds(std::string_view topic);
  std::uint64_t rejected() const { return rejected_; }

 private:
  view::SceneBuilder builder_;
  std::uint64_t rejected_ = 0;
};

}  // namespace pogo::dds
