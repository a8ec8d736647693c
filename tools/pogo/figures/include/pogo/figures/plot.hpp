#pragma once
// Figures through gnuplot (Debian's gnuplot-nox, pngcairo terminal).

#include <filesystem>
#include <string>

#include "pogo/sim/sweep.hpp"

namespace pogo::cli {

/// Runs a gnuplot script; throws std::runtime_error if gnuplot is missing or fails.
void run_gnuplot(const std::string& script);

/// Mean and spread (one standard deviation) of both modes against the factor, for both energy metrics.
/// `data` holds the columns that write_factor_table() writes.
void plot_factor(sim::Factor factor, const std::filesystem::path& data, const std::filesystem::path& png);

/// The paper's Fig. 5 from a series CSV written by write_series_csv(): rotor-force norm, position,
/// spring length and spring force against time.
void plot_reference(const std::filesystem::path& series_csv, const std::filesystem::path& png, const std::string& title);

}  // namespace pogo::cli
