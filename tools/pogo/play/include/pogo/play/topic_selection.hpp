#pragma once
// Which recorded topics play (--topics) and under which names (--remap). Both apply to the names as
// recorded (what `pogo info` shows): the filter chooses, then the remap renames.

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace pogo::play {

class TopicSelection {
 public:
  /// Exact names or shell globs (*, ?, [...]; `*` also crosses '/': "pogo/*" is every pogo topic), each
  /// matched against the whole name. No patterns: every topic. Throws std::invalid_argument for an
  /// empty pattern.
  explicit TopicSelection(std::vector<std::string> patterns = {});
  bool selects(std::string_view topic) const;
  /// Patterns that selected none of `topics` (to warn about a typo).
  std::vector<std::string> unmatched(const std::vector<std::string>& topics) const;

 private:
  std::vector<std::string> patterns_;
};

class TopicRemap {
 public:
  /// Rules "FROM=TO" with exact topic names. Throws std::invalid_argument naming --remap and the rule
  /// for a rule without '=', an empty side, or a second rule for the same FROM.
  explicit TopicRemap(const std::vector<std::string>& rules = {});
  /// The name `topic` plays under (itself when no rule renames it).
  const std::string& apply(const std::string& topic) const;
  /// FROM names that are not among `topics` (to warn about a typo).
  std::vector<std::string> unmatched(const std::vector<std::string>& topics) const;

 private:
  std::map<std::string, std::string, std::less<>> rules_;
};

}  // namespace pogo::play
