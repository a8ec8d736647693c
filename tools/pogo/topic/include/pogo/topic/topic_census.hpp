#pragma once
// What `pogo topic list` prints: every topic seen on the domain with its live writers and readers, as
// discovery reports them (like `ros2 topic list -v`), beside the project's topic table. Pure: the
// discovery callbacks feed it; tests drive it directly.

#include <array>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace pogo::cli {

class TopicCensus {
 public:
  using Guid = std::array<std::uint8_t, 16>;
  enum class Side { kWriter, kReader };

  /// An endpoint discovered (present) or gone (removed) on `topic` with `type`.
  void update(Side side, const std::string& topic, const std::string& type, const Guid& guid, bool present);

  struct Row {
    std::string topic;
    std::string type;      ///< as announced (several types on one name are joined with " | ")
    std::string profile;   ///< from the project table; empty for a topic not of the project
    std::size_t writers = 0;
    std::size_t readers = 0;
    bool project = false;  ///< in pogo/dds/topics.hpp
  };
  /// The project's topics first, in table order (also those nobody uses now, with 0 and 0), then any
  /// other topic seen, by name.
  std::vector<Row> rows() const;
  /// The live writers of one topic.
  std::size_t writers(const std::string& topic) const;

 private:
  struct Endpoints {
    std::set<std::string> types;
    std::set<Guid> writers;
    std::set<Guid> readers;
  };
  std::map<std::string, Endpoints> topics_;
};

/// The rows as aligned text, one line per topic: name, type, writers, readers, profile.
std::string format_census(const std::vector<TopicCensus::Row>& rows);

}  // namespace pogo::cli
