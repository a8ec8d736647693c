#pragma once
// Figures through gnuplot (Debian's gnuplot-nox, pngcairo terminal). Every figure names its model, contact model
// and integrator in its title (`caption`), and keeps its legend outside the plotting area.

#include <filesystem>
#include <optional>
#include <string>
#include <utility>

#include "pogo/sim/run.hpp"
#include "pogo/sim/sweep.hpp"

namespace pogo::cli {

/// Runs a gnuplot script; throws std::runtime_error if gnuplot is missing or fails.
void run_gnuplot(const std::string& script);

/// A path or text inside single quotes for a gnuplot script ('' is a quote there).
std::string gnuplot_quoted(const std::string& s);

/// Mean and 95 % interval of both modes against the factor, one panel per energy metric (eq. 7, norm, J).
/// `data` holds the columns that write_factor_table() writes.
void plot_factor(sim::Factor factor, const std::filesystem::path& data, const std::filesystem::path& png,
                 const std::string& caption);

/// The savings (whole run in eq. 7 and J, per cycle in J) and the bounces per run against the factor, with
/// their 95 % intervals, from the same table.
void plot_saving(sim::Factor factor, const std::filesystem::path& data, const std::filesystem::path& png,
                 const std::string& caption);

/// The first whole contact of a recorded run, widened by half its length on each side [s]; none without one.
std::optional<std::pair<double, double>> first_contact_window(const sim::RunResult& run);

/// The paper's Fig. 5 from two series CSVs written by write_series_csv() (the bounce run and the hover run of the
/// same seed): rotor-force norm and height over the run, spring length and force over `zoom_s` (one contact),
/// the hover run overlaid on each. `rotors`: 2 (planar) or 4.
void plot_reference(const std::filesystem::path& bounce_csv, const std::filesystem::path& hover_csv, int rotors,
                    const std::optional<std::pair<double, double>>& zoom_s, const std::filesystem::path& png,
                    const std::string& caption);

}  // namespace pogo::cli
