#pragma once
#include <filesystem>

#include "pogo/sim/run.hpp"

namespace pogo::cli {

/// Writes a run's time series: t, position, attitude, phase, contact, spring length and force, rotor forces.
void write_series_csv(const std::filesystem::path& path, const sim::RunResult& run);

}  // namespace pogo::cli
