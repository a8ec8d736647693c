#pragma once
// A recording (MCAP) decoded into the series `pogo report` analyses: every topic tallied, the graph's
// samples converted as the services convert them (pogo/msg/convert.hpp), truth and radio status
// for the report's own fields.

#include <string>

#include "pogo/report/recording.hpp"

namespace pogo::cli {

/// Reads what is readable: a damaged or cut file gives its readable part with Recording::damaged set.
/// Throws std::runtime_error when the file cannot be opened as MCAP at all.
report::Recording read_flight_recording(const std::string& path);

}  // namespace pogo::cli
