#include "pogo/mocap_bridge/readers.hpp"

#include <algorithm>
#include <iterator>
#include <set>
#include <sstream>

namespace pogo::mocap_bridge {

std::size_t readers_in_graph(const std::vector<std::string>& readers, const char* graph) {
  if (graph == nullptr) return readers.size();
  std::istringstream names(graph);
  const std::set<std::string> running{std::istream_iterator<std::string>(names), std::istream_iterator<std::string>()};
  return static_cast<std::size_t>(
      std::count_if(readers.begin(), readers.end(), [&](const std::string& r) { return running.count(r) != 0; }));
}

}  // namespace pogo::mocap_bridge
