#pragma once
// `pogo topic hz`'s rates per vehicle: each one for a few vehicles; for a fleet the spread (slowest, median, fastest)
// and the vehicles well below the median by name, so one line still says which vehicle is starved.

#include <cstdint>
#include <map>
#include <string>

namespace pogo::topic {

/// Every vehicle listed up to this many; beyond, the summary.
inline constexpr std::size_t kListedVehicles = 8;

/// counts: samples per vehicle over dt_s seconds. "" for fewer than two vehicles.
std::string format_vehicle_rates(const std::map<std::uint16_t, std::size_t>& counts, double dt_s);

}  // namespace pogo::topic
