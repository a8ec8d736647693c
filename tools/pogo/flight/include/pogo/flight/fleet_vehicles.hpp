#pragma once
// Which vehicles a fleet command flies: a list the operator gives ("1,2,5-9") or every vehicle the graph tracks.

#include <optional>
#include <string>
#include <vector>

#include "pogo/dds/endpoints.hpp"

namespace pogo::flight {

/// "all" -> an empty list (find them: discover_vehicles); "1,2,5-9" -> 1 2 5 6 7 8 9, sorted, each once. Ids in
/// 1..65535; std::invalid_argument naming the bad part otherwise.
std::vector<int> parse_vehicle_list(const std::string& text);

/// The vehicles whose states come (pogo/state/frame): listens until no new one has shown up for settle_s, at least
/// settle_s and at most max_s; sorted. Empty when none came.
std::vector<int> discover_vehicles(dds::Participant& p, double settle_s = 1.0, double max_s = 10.0);

}  // namespace pogo::flight
