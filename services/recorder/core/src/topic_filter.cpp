#include "pogo/recorder/topic_filter.hpp"

#include <fnmatch.h>

#include <stdexcept>

namespace pogo::recorder {

namespace {

bool any_matches(const std::vector<std::string>& patterns, const std::string& topic) {
  for (const auto& p : patterns) {
    if (fnmatch(p.c_str(), topic.c_str(), 0) == 0) return true;
  }
  return false;
}

void check(const std::vector<std::string>& patterns, const char* which) {
  for (const auto& p : patterns) {
    if (p.empty()) throw std::invalid_argument(std::string(which) + ": an empty topic pattern");
  }
}

}  // namespace

TopicFilter::TopicFilter(std::vector<std::string> include, std::vector<std::string> exclude)
    : include_(std::move(include)), exclude_(std::move(exclude)) {
  check(include_, "include");
  check(exclude_, "exclude");
}

bool TopicFilter::matches(std::string_view topic) const {
  const std::string t(topic);
  if (!include_.empty() && !any_matches(include_, t)) return false;
  return !any_matches(exclude_, t);
}

}  // namespace pogo::recorder
