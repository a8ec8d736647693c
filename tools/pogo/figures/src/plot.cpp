#include "pogo/figures/plot.hpp"

#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>

namespace pogo::cli {
namespace {

// Column numbers of write_factor_table(): value 1; per metric mean, sd, ci95 for hover (sum, norm, j) then bounce;
// then savings (value, ci95) and the impact statistics.
constexpr int kHoverSumCol = 2;
constexpr int kBounceOffset = 9;
constexpr int kSavingSumCol = 20;
constexpr int kSavingJCol = 24;
constexpr int kCycleSavingJCol = 28;
constexpr int kBouncesCol = 30;
constexpr int kCrashesCol = 47;

std::string quoted(const std::filesystem::path& p) { return gnuplot_quoted(p.string()); }

std::string header(const std::filesystem::path& png, int width, int height) {
  std::ostringstream g;
  g << "set terminal pngcairo size " << width << ',' << height << " font ',11'\n"
    << "set output " << quoted(png) << "\n"
    << "set datafile separator ','\n"
    // An interval of one run is an empty field: drawn as none (valid() is false for a missing field), while a missing
    // mean is no point.
    << "ci(c) = valid(c) ? column(c) : 0\n"
    << "set key outside right top vertical Left reverse\nset grid\n";
  return g.str();
}

}  // namespace

std::string gnuplot_quoted(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

void run_gnuplot(const std::string& script) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    throw std::runtime_error("gnuplot is not installed (apt-get install gnuplot-nox); the CSV files are written");
  }
  FILE* pipe = popen("gnuplot", "w");
  if (pipe == nullptr) throw std::runtime_error("cannot start gnuplot");
  const bool written = std::fwrite(script.data(), 1, script.size(), pipe) == script.size();
  const int status = pclose(pipe);
  if (!written || status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("gnuplot failed to draw a figure");
  }
}

void plot_factor(sim::Factor factor, const std::filesystem::path& data, const std::filesystem::path& png,
                 const std::string& caption) {
  std::ostringstream g;
  g << header(png, 1000, 1100) << "set style fill transparent solid 0.25 noborder\n"
    << "set multiplot layout 3,1 title \"Energy against " << sim::factor_unit(factor) << " (mean, 95 % interval)\\n"
    << caption << "\"\n"
    << "set xlabel '" << sim::factor_unit(factor) << "'\n";
  const std::string d = quoted(data);
  const auto panel = [&](int hover_col, const char* ylabel) {
    const int bounce_col = hover_col + kBounceOffset;
    const auto band = [&](int col, const char* colour) {
      std::ostringstream b;
      b << d << " skip 1 using 1:($" << col << "-ci(" << col + 2 << ")):($" << col << "+ci(" << col + 2
        << ")) with filledcurves lc rgb '" << colour << "' notitle";
      return b.str();
    };
    g << "set ylabel '" << ylabel << "'\n"
      << "plot " << band(hover_col, "#1f77b4") << ", " << d << " skip 1 using 1:" << hover_col
      << " with linespoints lc rgb '#1f77b4' pt 7 ps 0.6 title 'hover', " << band(bounce_col, "#d62728") << ", " << d
      << " skip 1 using 1:" << bounce_col << " with linespoints lc rgb '#d62728' pt 5 ps 0.6 title 'bounce'\n";
  };
  panel(kHoverSumCol, "eq. 7: integral of sum f_i [N s]");
  panel(kHoverSumCol + 3, "integral of |f| [N s]");
  panel(kHoverSumCol + 6, "rotor power model [J]");
  g << "unset multiplot\n";
  run_gnuplot(g.str());
}

void plot_saving(sim::Factor factor, const std::filesystem::path& data, const std::filesystem::path& png,
                 const std::string& caption) {
  const std::string d = quoted(data);
  const auto saving = [&](int col, const char* colour, int pt, const char* title) {
    std::ostringstream s;
    s << d << " skip 1 using 1:(100*$" << col << "):(100*ci(" << col + 1 << ")) with yerrorlines lc rgb '" << colour
      << "' pt " << pt << " ps 0.6 title '" << title << "'";
    return s.str();
  };
  std::ostringstream g;
  // Both panels over every value swept: the saving's points end where the runs crashed, the crashes' do not.
  // Margins fixed, so that keys of different widths leave the panels' x axes aligned.
  g << header(png, 1000, 800) << "stats " << d << " skip 1 using 1 nooutput\nset xrange [STATS_min:STATS_max]\n"
    << "set lmargin at screen 0.09\nset rmargin at screen 0.66\n"
    << "set multiplot layout 2,1 title \"Saving and bounces against " << sim::factor_unit(factor)
    << " (mean, 95 % interval)\\n" << caption << "\"\n"
    << "set xlabel '" << sim::factor_unit(factor) << "'\n"
    << "set ylabel 'saving, 1 - bounce / hover [%]'\nset xzeroaxis lt -1\n"
    << "plot " << saving(kSavingSumCol, "#7f7f7f", 4, "eq. 7, whole run") << ", "
    << saving(kSavingJCol, "#d62728", 7, "J, whole run") << ", " << saving(kCycleSavingJCol, "#2ca02c", 5, "J, per cycle")
    << "\n"
    // The crashed runs on the right axis: where every run crashed the saving has no point, and the figure says why
    // rather than just stopping.
    << "set ylabel 'bounces per run'\nunset xzeroaxis\nset y2label 'crashed runs (hover and bounce)'\nset y2tics\n"
    << "stats " << d << " skip 1 using " << kCrashesCol << " name 'C' nooutput\nset y2range [0:(C_max > 0 ? C_max : 1)]\n"
    << "set key at screen 0.99, screen 0.46 right top\n"
    << "plot " << d << " skip 1 using 1:" << kBouncesCol << ":(ci(" << kBouncesCol + 2 << "))"
    << " with yerrorlines lc rgb '#9467bd' pt 7 ps 0.6 title 'drops in the run', " << d << " skip 1 using 1:" << kCrashesCol
    << " axes x1y2 with impulses lw 4 lc rgb '#000000' title 'crashed (right axis)'\n"
    << "unset multiplot\n";
  run_gnuplot(g.str());
}

std::optional<std::pair<double, double>> first_contact_window(const sim::RunResult& run) {
  double start = 0.0;
  bool in = false;
  for (const sim::Sample& s : run.series) {
    if (s.contact && !in) {
      in = true;
      start = s.t_s;
    } else if (!s.contact && in) {
      const double pad = 0.5 * (s.t_s - start);
      return std::make_pair(start - pad, s.t_s + pad);
    }
  }
  return std::nullopt;
}

void plot_reference(const std::filesystem::path& bounce_csv, const std::filesystem::path& hover_csv, int rotors,
                    const std::optional<std::pair<double, double>>& zoom_s, const std::filesystem::path& png,
                    const std::string& caption) {
  const std::string b = quoted(bounce_csv);
  const std::string h = quoted(hover_csv);
  std::string norm = "sqrt(";
  for (int i = 0; i < rotors; ++i) norm += (i > 0 ? "+$" : "$") + std::to_string(12 + i) + "**2";
  norm += ")";
  std::ostringstream g;
  g << header(png, 1000, 1200) << "set multiplot layout 4,1 title \"" << caption << "\"\n"
    << "set xlabel 't [s]'\n"
    << "set ylabel '|f| [N]'\nplot " << h << " skip 1 using 1:(" << norm << ") with lines lc rgb '#1f77b4' title 'hover', "
    << b << " skip 1 using 1:(" << norm << ") with lines lc rgb '#d62728' title 'bounce'\n"
    << "set ylabel 'z [m]'\nplot " << h << " skip 1 using 1:4 with lines lc rgb '#1f77b4' title 'hover', " << b
    << " skip 1 using 1:4 with lines lc rgb '#d62728' title 'bounce'\n";
  if (zoom_s) {
    g << "set xrange [" << zoom_s->first << ':' << zoom_s->second << "]\n"
      << "set xlabel 't [s] (the first contact)'\n";
  }
  g << "set ylabel 'spring length [m]'\nplot " << h << " skip 1 using 1:10 with lines dt 2 lw 2 lc rgb '#1f77b4' title 'hover', "
    << b << " skip 1 using 1:10 with linespoints lc rgb '#d62728' pt 7 ps 0.3 title 'bounce'\n"
    << "set ylabel 'spring force [N]'\nplot " << h << " skip 1 using 1:11 with lines dt 2 lw 2 lc rgb '#1f77b4' title 'hover', "
    << b << " skip 1 using 1:11 with linespoints lc rgb '#d62728' pt 7 ps 0.3 title 'bounce'\n"
    << "unset multiplot\n";
  run_gnuplot(g.str());
}

}  // namespace pogo::cli
