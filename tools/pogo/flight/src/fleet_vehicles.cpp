#include "pogo/flight/fleet_vehicles.hpp"

#include <chrono>
#include <set>
#include <stdexcept>

#include "pogo/dds/topics.hpp"
#include "pogo/dds/trigger.hpp"

namespace pogo::flight {
namespace {

int vehicle_id(const std::string& word, const std::string& text) {
  std::size_t used = 0;
  int v = 0;
  try {
    v = std::stoi(word, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != word.size() || v < 1 || v > 65535) {
    throw std::invalid_argument("vehicles '" + text + "': '" + word + "' is not a vehicle id (1..65535)");
  }
  return v;
}

}  // namespace

std::vector<int> parse_vehicle_list(const std::string& text) {
  if (text == "all") return {};
  std::set<int> ids;
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto comma = text.find(',', start);
    const std::string part = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto dash = part.find('-');
    if (dash == std::string::npos) {
      ids.insert(vehicle_id(part, text));
    } else {
      const int from = vehicle_id(part.substr(0, dash), text), to = vehicle_id(part.substr(dash + 1), text);
      if (to < from) throw std::invalid_argument("vehicles '" + text + "': the range '" + part + "' runs backwards");
      for (int v = from; v <= to; ++v) ids.insert(v);
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return {ids.begin(), ids.end()};
}

std::vector<int> discover_vehicles(dds::Participant& p, double settle_s, double max_s) {
  dds::Reader<msg::StateFramePubSubType> states(p, dds::kStateFrameTopic);
  dds::Trigger trigger;
  trigger.attach(states.data_condition());
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  auto last_new = start;
  std::set<int> seen;
  const auto since = [](clock::time_point t) { return std::chrono::duration<double>(clock::now() - t).count(); };
  while (since(start) < max_s && !dds::Shutdown::requested()) {
    if (since(start) >= settle_s && since(last_new) >= settle_s && !seen.empty()) break;
    trigger.wait(0.1);
    for (const auto& f : states.take_all()) {
      for (const auto& s : f.states()) {
        if (seen.insert(s.vehicle_id()).second) last_new = clock::now();
      }
    }
  }
  return {seen.begin(), seen.end()};
}

}  // namespace pogo::flight
