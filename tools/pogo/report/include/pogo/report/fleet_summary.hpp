#pragma once
// What `pogo mission --vehicles` prints for a fleet: one row per vehicle (its own flight's numbers, or why it did not
// finish) and the fleet's line (how many flew, the spread of savings, the worst hover error and latency).

#include <optional>
#include <string>
#include <vector>

#include "pogo/report/flight_summary.hpp"

namespace pogo::report {

struct FleetRow {
  int vehicle = 0;
  std::optional<FlightSummary> flown;  ///< empty: the flight ended early
  std::string failure;                 ///< why, when it did
};

/// The table and the fleet's line, each line ending in a newline. Rows in the order given.
std::string format_fleet_summary(const std::vector<FleetRow>& rows);

}  // namespace pogo::report
