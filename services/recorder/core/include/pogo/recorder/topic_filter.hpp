#pragma once
// Which topics a recording takes: those matching any include pattern and no exclude pattern.
// Patterns are shell globs (fnmatch without FNM_PATHNAME, so `pogo/*` also takes `pogo/mocap/pose`).

#include <string>
#include <string_view>
#include <vector>

namespace pogo::recorder {

class TopicFilter {
 public:
  /// An empty include list takes every topic. Throws std::invalid_argument for an empty pattern.
  TopicFilter(std::vector<std::string> include, std::vector<std::string> exclude);
  bool matches(std::string_view topic) const;

 private:
  std::vector<std::string> include_;
  std::vector<std::string> exclude_;
};

}  // namespace pogo::recorder
