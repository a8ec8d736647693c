#pragma once
// pogo identify's figures: per flight, every bounce's piece with its time measured from the bounce's lowest pose, the
// measured heights as points over the re-simulated ones, and the thrust the re-simulation's motors made. Through
// gnuplot (pogo/figures/plot.hpp); the CSV beside each PNG holds the plotted numbers.

#include <filesystem>
#include <string>
#include <vector>

#include "pogo/identify/identification.hpp"

namespace pogo::cli {

/// Writes DIR/bounces_<flight>.csv and .png per flight with bounces; returns the figures that could not be drawn.
std::vector<std::string> write_identify_figures(const std::filesystem::path& dir, const std::vector<identify::FlightSeries>& flights,
                                                const identify::Identification& id);

}  // namespace pogo::cli
