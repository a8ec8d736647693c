#include "pogo/play/topic_selection.hpp"

#include <fnmatch.h>

#include <algorithm>
#include <stdexcept>

namespace pogo::play {

TopicSelection::TopicSelection(std::vector<std::string> patterns) : patterns_(std::move(patterns)) {
  for (const auto& p : patterns_) {
    if (p.empty()) throw std::invalid_argument("--topics: empty topic name or pattern");
  }
}

bool TopicSelection::selects(std::string_view topic) const {
  if (patterns_.empty()) return true;
  const std::string name(topic);
  return std::any_of(patterns_.begin(), patterns_.end(),
                     [&](const std::string& p) { return p == name || ::fnmatch(p.c_str(), name.c_str(), 0) == 0; });
}

std::vector<std::string> TopicSelection::unmatched(const std::vector<std::string>& topics) const {
  std::vector<std::string> out;
  for (const auto& p : patterns_) {
    if (std::none_of(topics.begin(), topics.end(), [&](const std::string& t) { return TopicSelection({p}).selects(t); })) {
      out.push_back(p);
    }
  }
  return out;
}

TopicRemap::TopicRemap(const std::vector<std::string>& rules) {
  for (const auto& rule : rules) {
    const std::size_t eq = rule.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("--remap '" + rule + "': expected FROM=TO");
    std::string from = rule.substr(0, eq), to = rule.substr(eq + 1);
    if (from.empty() || to.empty()) throw std::invalid_argument("--remap '" + rule + "': empty topic name");
    if (!rules_.emplace(std::move(from), std::move(to)).second) {
      throw std::invalid_argument("--remap '" + rule + "': topic '" + rule.substr(0, eq) + "' is remapped twice");
    }
  }
}

const std::string& TopicRemap::apply(const std::string& topic) const {
  const auto it = rules_.find(topic);
  return it == rules_.end() ? topic : it->second;
}

std::vector<std::string> TopicRemap::unmatched(const std::vector<std::string>& topics) const {
  std::vector<std::string> out;
  for (const auto& [from, to] : rules_) {
    if (std::find(topics.begin(), topics.end(), from) == topics.end()) out.push_back(from);
  }
  return out;
}

}  // namespace pogo::play
