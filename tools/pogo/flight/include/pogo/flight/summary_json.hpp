#pragma once
// A flight's summary as the one-line JSON that pogo mission prints and pogo experiment keeps per flight.

#include <nlohmann/json.hpp>

#include "pogo/report/flight_summary.hpp"

namespace pogo::flight {

nlohmann::ordered_json summary_json(const report::FlightSummary& s);

}  // namespace pogo::flight
