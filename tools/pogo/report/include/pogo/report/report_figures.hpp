#pragma once
// The figures of `pogo report`: per vehicle, the CSV tables and a gnuplot script beside each PNG, so
// `gnuplot NAME.gp` in the folder draws it again.

#include <filesystem>
#include <string>
#include <vector>

#include "pogo/report/flight_report.hpp"
#include "pogo/report/summary_markdown.hpp"

namespace pogo::cli {

struct ReportFigures {
  std::vector<report::FigureNote> notes;  ///< drawn, or omitted with the reason
  std::vector<std::string> errors;        ///< figures gnuplot failed to draw (the CSV files are written)
};

/// Writes into `dir` (which must exist); throws std::runtime_error when a file cannot be written.
ReportFigures write_report_figures(const std::filesystem::path& dir, const report::FlightReport& report,
                                   const report::Recording& recording);

}  // namespace pogo::cli
