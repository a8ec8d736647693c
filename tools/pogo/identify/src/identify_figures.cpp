#include "pogo/identify/identify_figures.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "pogo/figures/plot.hpp"

namespace pogo::cli {

std::vector<std::string> write_identify_figures(const std::filesystem::path& dir, const std::vector<identify::FlightSeries>& flights,
                                                const identify::Identification& id) {
  std::vector<std::string> errors;
  for (std::size_t fi = 0; fi < flights.size(); ++fi) {
    const identify::FlightSeries& s = flights[fi];
    const std::string base = "bounces_" + s.name;
    const std::filesystem::path csv = dir / (base + ".csv");
    int bounces = 0;
    {
      std::ofstream out(csv);
      out << "bounce,t_from_contact_s,z_measured_m,z_simulated_m,force_simulated_n\n";
      const auto& traces = id.fit.traces[fi];
      for (const identify::BounceAccount& b : id.bounces) {
        if (b.flight != fi) continue;
        ++bounces;
        for (std::size_t k = 0; k < traces.size(); ++k) {
          const identify::VerticalTrace& tr = traces[k];
          if (tr.touchdown_t_s.empty() || std::abs(tr.touchdown_t_s.front() - b.contact_t_s) > 0.1) continue;
          const std::size_t first = id.fit.first_pose[fi][k];
          for (std::size_t i = 0; i < tr.z_m.size(); ++i) {
            out << bounces << ',' << s.pose_t_s[first + i] - b.contact_t_s << ',' << s.position_m[first + i].z() << ','
                << tr.z_m[i] << ',' << tr.force_n[i] << '\n';
          }
          out << "\n\n";  // a gnuplot data block per bounce
          break;
        }
      }
      out.close();
      if (!out) {
        errors.push_back("cannot write " + csv.string());
        continue;
      }
    }
    if (bounces == 0) continue;
    const std::filesystem::path png = dir / (base + ".png");
    std::ostringstream g;
    const std::string d = gnuplot_quoted(csv.string());
    g << "set terminal pngcairo noenhanced size 1000,800 font ',11'\nset output " << gnuplot_quoted(png.string()) << "\n"
      << "set datafile separator ','\nset grid\nset key outside right top\nset multiplot layout 2,1 title "
      << gnuplot_quoted(s.name + ": " + std::to_string(bounces) + " bounces, measured (points) against re-simulated (lines) "
                                                                  "with the identified parameters")
      << "\nset ylabel 'height [m]'\nset xlabel 't from the lowest pose [s]'\n"
      << "plot " << d << " using 2:3 skip 1 with points pt 7 ps 0.4 lc rgb '#1f77b4' title 'measured', " << d
      << " using 2:4 skip 1 with lines lc rgb '#d62728' title 're-simulated'\n"
      << "set ylabel 'motors force [N]'\nplot " << d << " using 2:5 skip 1 with lines lc rgb '#2ca02c' title 're-simulated force'\n"
      << "unset multiplot\n";
    try {
      run_gnuplot(g.str());
    } catch (const std::runtime_error& e) {
      errors.push_back(png.string() + ": " + e.what());
    }
  }
  return errors;
}

}  // namespace pogo::cli
