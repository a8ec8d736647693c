#include "pogo/topic/topic_census.hpp"

#include <iomanip>
#include <sstream>

#include "pogo/dds/topics.hpp"

namespace pogo::cli {

void TopicCensus::update(Side side, const std::string& topic, const std::string& type, const Guid& guid, bool present) {
  Endpoints& e = topics_[topic];
  std::set<Guid>& set = side == Side::kWriter ? e.writers : e.readers;
  if (present) {
    set.insert(guid);
    e.types.insert(type);
  } else {
    set.erase(guid);
  }
}

std::size_t TopicCensus::writers(const std::string& topic) const {
  const auto it = topics_.find(topic);
  return it == topics_.end() ? 0 : it->second.writers.size();
}

std::vector<TopicCensus::Row> TopicCensus::rows() const {
  std::vector<Row> out;
  const auto fill = [](Row& r, const Endpoints& e) {
    std::string types;
    for (const auto& t : e.types) types += (types.empty() ? "" : " | ") + t;
    if (!types.empty()) r.type = types;
    r.writers = e.writers.size();
    r.readers = e.readers.size();
  };
  for (const auto& t : dds::kAllTopics) {
    Row r{std::string(t.name), std::string(t.type), std::string(t.profile), 0, 0, true};
    if (const auto it = topics_.find(r.topic); it != topics_.end()) fill(r, it->second);
    out.push_back(r);
  }
  for (const auto& [name, e] : topics_) {
    bool known = false;
    for (const auto& t : dds::kAllTopics) known = known || t.name == name;
    if (known) continue;
    Row r{name, "", "", 0, 0, false};
    fill(r, e);
    out.push_back(r);
  }
  return out;
}

std::string format_census(const std::vector<TopicCensus::Row>& rows) {
  std::ostringstream s;
  s << std::left << std::setw(26) << "topic" << std::setw(30) << "type" << std::setw(9) << "writers" << std::setw(9) << "readers"
    << "profile\n";
  for (const auto& r : rows) {
    s << std::left << std::setw(26) << r.topic << std::setw(30) << r.type << std::setw(9) << r.writers << std::setw(9) << r.readers
      << (r.project ? r.profile : std::string("(not a project topic)")) << "\n";
  }
  return s.str();
}

}  // namespace pogo::cli
