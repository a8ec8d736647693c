#include "pogo/figures/plot.hpp"

#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>

namespace pogo::cli {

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

void plot_factor(sim::Factor factor, const std::filesystem::path& data, const std::filesystem::path& png) {
  std::ostringstream g;
  g << "set terminal pngcairo size 900,900 font ',11'\n"
    << "set output '" << png.string() << "'\n"
    << "set datafile separator ','\nset datafile missing 'nan'\n"
    << "set key top left\nset grid\nset style fill transparent solid 0.25 noborder\n"
    << "set multiplot layout 2,1 title 'Energy against " << sim::factor_unit(factor)
    << " (mean and one standard deviation)'\n"
    << "set xlabel '" << sim::factor_unit(factor) << "'\n";
  // Columns: value, then for hover and bounce: sum mean, sum sd, norm mean, norm sd.
  const auto panel = [&](int hover_col, const char* ylabel) {
    const int bounce_col = hover_col + 4;
    g << "set ylabel '" << ylabel << "'\n"
      << "plot '" << data.string() << "' skip 1 using 1:($" << hover_col << "-$" << hover_col + 1 << "):($" << hover_col
      << "+$" << hover_col + 1 << ") with filledcurves lc rgb '#1f77b4' notitle, "
      << "'' skip 1 using 1:" << hover_col << " with linespoints lc rgb '#1f77b4' pt 7 ps 0.6 title 'hover', "
      << "'' skip 1 using 1:($" << bounce_col << "-$" << bounce_col + 1 << "):($" << bounce_col << "+$"
      << bounce_col + 1 << ") with filledcurves lc rgb '#d62728' notitle, "
      << "'' skip 1 using 1:" << bounce_col << " with linespoints lc rgb '#d62728' pt 5 ps 0.6 title 'bounce'\n";
  };
  panel(2, "energy, eq. 7: integral of sum f_i [N s]");
  panel(4, "energy, integral of |f| [N s]");
  g << "unset multiplot\n";
  run_gnuplot(g.str());
}

void plot_reference(const std::filesystem::path& series_csv, const std::filesystem::path& png, const std::string& title) {
  std::ostringstream g;
  std::string d = "'";
  d.append(series_csv.string()).append("'");
  g << "set terminal pngcairo size 900,1100 font ',11'\n"
    << "set output '" << png.string() << "'\n"
    << "set datafile separator ','\nset grid\nset key top right\n"
    << "set multiplot layout 4,1 title '" << title << "'\n"
    << "set xlabel 't [s]'\n"
    << "set ylabel '|f| [N]'\nplot " << d << " skip 1 using 1:(sqrt($12**2+$13**2)) with lines lc rgb '#444444' title 'rotor-force norm'\n"
    << "set ylabel 'position [m]'\nplot " << d << " skip 1 using 1:2 with lines title 'x', '' skip 1 using 1:4 with lines title 'z'\n"
    << "set ylabel 'l [m]'\nplot " << d << " skip 1 using 1:10 with lines lc rgb '#2ca02c' title 'spring length'\n"
    << "set ylabel 'f_s [N]'\nplot " << d << " skip 1 using 1:11 with lines lc rgb '#9467bd' title 'spring force'\n"
    << "unset multiplot\n";
  run_gnuplot(g.str());
}

}  // namespace pogo::cli
