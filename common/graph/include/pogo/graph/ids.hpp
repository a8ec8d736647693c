#pragma once
// The two scalar kinds every sample carries.

#include <cstdint>

namespace pogo::graph {

using VehicleId = std::uint16_t;  ///< the IDL's `@key unsigned short vehicle_id`
using StampNs = std::int64_t;     ///< nanoseconds of the graph clock (pogo/dds graph_clock.hpp: the host's CLOCK_REALTIME, not stepping within a process)

}  // namespace pogo::graph
