#pragma once
// summary.md of `pogo report`, rendered from the analysis (pure: returns the text).

#include <string>
#include <vector>

#include "pogo/report/flight_report.hpp"

namespace pogo::report {

/// A figure the command drew, or could not draw (then `omitted` says why).
struct FigureNote {
  std::string png;
  std::string what;
  std::vector<std::string> data;  ///< the CSV files it draws, beside it
  std::string omitted;
};

struct SummaryContext {
  std::string recording;  ///< the file as the user named it
  std::vector<FigureNote> figures;
};

std::string render_summary(const FlightReport& report, const SummaryContext& context);

}  // namespace pogo::report
