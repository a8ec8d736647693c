#include "pogo/report/report_figures.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "pogo/figures/csv_stream.hpp"
#include "pogo/figures/plot.hpp"

namespace pogo::cli {
namespace {

using report::FigureNote;
using report::FlightReport;
using report::Recording;
using report::VehicleReport;

class Csv {
 public:
  Csv(const std::filesystem::path& path, const char* header) : path_(path), out_(path) {
    if (!out_) throw std::runtime_error("cannot write " + path.string());
    out_.precision(9);
    empty_when_not_finite(out_);
    out_ << header << '\n';
  }
  std::ostream& row() { return out_; }
  void close() {
    out_.close();
    if (!out_) throw std::runtime_error("error writing " + path_.string());
  }

 private:
  std::filesystem::path path_;
  std::ofstream out_;
};

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

std::string quoted(const std::string& s) { return gnuplot_quoted(s); }

/// Panels against time share the recording's time axis and left margin, so they line up.
std::string preamble(const std::string& png, int width, int height, double duration_s) {
  std::ostringstream g;
  g << "set terminal pngcairo noenhanced size " << width << ',' << height << " font ',11'\n"
    << "set output " << quoted(png) << "\n"
    << "set datafile separator ','\nset grid\nset key top right\nset lmargin 16\n"
    << "set offsets 0, 0, graph 0.05, graph 0.05\nset xlabel 't [s]'\n";
  if (duration_s > 0.0) g << "set xrange [0:" << duration_s << "]\n";
  return g.str();
}

const char* source_name(report::TrackSource s) { return s == report::TrackSource::kTruth ? "emulator truth" : "estimated state"; }

class FigureWriter {
 public:
  FigureWriter(std::filesystem::path dir, ReportFigures& out) : dir_(std::move(dir)), out_(out) {}

  /// Saves the script beside the PNG and draws it from inside the folder (the script names files relatively).
  void draw(FigureNote note, const std::string& script) {
    const std::string gp = std::filesystem::path(note.png).replace_extension(".gp").string();
    write_text(dir_ / gp, script);
    try {
      run_gnuplot("cd " + quoted(dir_.string()) + "\n" + script);
    } catch (const std::runtime_error& e) {
      note.omitted = e.what();
      out_.errors.push_back(note.png + ": " + e.what());
    }
    out_.notes.push_back(std::move(note));
  }
  void omit(FigureNote note, const std::string& why) {
    note.omitted = why;
    out_.notes.push_back(std::move(note));
  }
  std::filesystem::path path(const std::string& name) const { return dir_ / name; }

 private:
  std::filesystem::path dir_;
  ReportFigures& out_;
};

void vehicle_figures(FigureWriter& w, const FlightReport& rep, const Recording& rec, const VehicleReport& v) {
  const std::string p = "v" + std::to_string(v.vehicle_id) + "_";
  const std::string track_csv = p + "track.csv", commands_csv = p + "commands.csv", truth_csv = p + "truth.csv",
                    energy_csv = p + "energy.csv", latency_csv = p + "latency.csv";
  const std::string title = "Vehicle " + std::to_string(v.vehicle_id);

  bool have_truth = false;
  bool have_commands = false;
  {
    Csv t(w.path(track_csv), "t_s,x_m,y_m,z_m,goal_x_m,goal_y_m,goal_z_m,goal_mode");
    for (const report::TrackPoint& x : v.track) {
      t.row() << x.t_s << ',' << x.position_m.x() << ',' << x.position_m.y() << ',' << x.position_m.z();
      if (x.has_goal) {
        t.row() << ',' << x.goal_m.x() << ',' << x.goal_m.y() << ',' << x.goal_m.z() << ',' << static_cast<int>(x.mode) << '\n';
      } else {
        t.row() << ",,,,\n";  // no goal yet: empty fields, as every CSV of the tools writes a missing value
      }
    }
    t.close();
    Csv c(w.path(commands_csv), "t_s,kind,phase,thrust_n");
    for (const graph::ControlCommand& x : rec.commands) {
      if (x.vehicle_id != v.vehicle_id) continue;
      have_commands = true;
      c.row() << rep.t_s(x.time.stamp_ns) << ',' << static_cast<int>(x.kind) << ',' << static_cast<int>(x.phase) << ','
              << x.thrust_n << '\n';
    }
    c.close();
    Csv r(w.path(truth_csv), "t_s,contact,spring_length_m,spring_force_n,f1_n,f2_n,f3_n,f4_n,rotor_sum_n");
    for (const graph::EmulatorTruth& x : rec.truth) {
      if (x.vehicle_id != v.vehicle_id) continue;
      have_truth = true;
      const auto& f = x.rotor_force_n;
      r.row() << rep.t_s(x.stamp_ns) << ',' << (x.contact ? 1 : 0) << ',' << x.spring_length_m << ',' << x.spring_force_n
              << ',' << f[0] << ',' << f[1] << ',' << f[2] << ',' << f[3] << ',' << f[0] + f[1] + f[2] + f[3] << '\n';
    }
    r.close();
    Csv e(w.path(energy_csv), "t_s,energy_sum_newton_s,energy_norm_newton_s,hover_sum_ns,hover_norm_ns,energy_j,hover_j");
    for (const report::EnergyPoint& x : v.energy) {
      e.row() << x.t_s << ',' << x.sum_ns << ',' << x.norm_ns << ',' << x.hover_sum_ns << ',' << x.hover_norm_ns << ',' << x.j
              << ',' << x.hover_j << '\n';
    }
    e.close();
    Csv l(w.path(latency_csv), "lower_us,upper_us,count");
    const auto& h = v.latency_histogram;
    for (std::size_t i = 0; i < h.counts.size(); ++i) {
      l.row() << h.bin_width_us * static_cast<double>(i) << ',' << h.bin_width_us * static_cast<double>(i + 1) << ','
              << h.counts[i] << '\n';
    }
    l.close();
  }

  {
    FigureNote n{p + "position.png", title + ": position against the goal", {track_csv}, ""};
    if (v.track.empty()) {
      w.omit(n, "no truth or state recorded");
    } else {
      std::ostringstream g;
      g << preamble(n.png, 900, 900, rep.duration_s) << "set multiplot layout 3,1 title '" << title << ": position ("
        << source_name(v.track_source) << ") against the goal'\n";
      const char* axes[] = {"x", "y", "z"};
      for (int a = 0; a < 3; ++a) {
        g << "set ylabel '" << axes[a] << " [m]'\nplot " << quoted(track_csv) << " skip 1 using 1:" << 2 + a
          << " with lines lc rgb '#1f77b4' title '" << axes[a] << "', '' skip 1 using 1:" << 5 + a
          << " with lines dt 2 lw 2 lc rgb '#d62728' title 'goal'\n";
      }
      g << "unset multiplot\n";
      w.draw(n, g.str());
    }
  }
  {
    FigureNote n{p + "phases.png", title + ": flight phases (goal mode, BHC phase, contact, command kind)",
                 {track_csv, commands_csv, truth_csv}, ""};
    if (!have_commands) {
      w.omit(n, "no commands recorded");
    } else {
      const bool goals = !v.track.empty() && !v.segments.empty();
      std::ostringstream g;
      g << preamble(n.png, 900, 1000, rep.duration_s) << "set multiplot layout " << 2 + (goals ? 1 : 0) + (have_truth ? 1 : 0)
        << ",1 title '" << title << ": flight phases'\nset key off\n";
      if (goals) {
        g << "set ylabel 'goal'\nset yrange [-0.5:3.5]\nset ytics ('hover' 0, 'bounce' 1, 'land' 2, 'e-stop' 3)\n"
          << "plot " << quoted(track_csv) << " skip 1 using 1:8 with steps lw 2 lc rgb '#2ca02c'\n";
      }
      g << "set ylabel 'BHC phase' offset -2,0\nset yrange [-0.5:4.5]\n"
        << "set ytics ('HOVER' 0, 'DESCEND' 1, 'COMPRESSION' 2, 'REBOUND' 3, 'ASCEND' 4)\n"
        << "plot " << quoted(commands_csv) << " skip 1 using 1:3 with steps lw 2 lc rgb '#1f77b4'\n";
      if (have_truth) {
        g << "set ylabel 'contact'\nset yrange [-0.2:1.2]\nset ytics ('air' 0, 'ground' 1)\n"
          << "plot " << quoted(truth_csv) << " skip 1 using 1:2 with steps lw 2 lc rgb '#8c564b'\n";
      }
      g << "set ylabel 'command'\nset yrange [-0.5:3.5]\nset ytics ('fly' 0, 'safe level' 1, 'stop' 2, 'e-stop' 3)\n"
        << "plot " << quoted(commands_csv) << " skip 1 using 1:2 with steps lw 2 lc rgb '#d62728'\nunset multiplot\n";
      w.draw(n, g.str());
    }
  }
  {
    FigureNote n{p + "thrust.png", title + ": commanded thrust and rotor forces", {commands_csv, truth_csv}, ""};
    if (!have_commands && !have_truth) {
      w.omit(n, "no commands or truth recorded");
    } else {
      std::ostringstream g;
      // The keys beside the plots (inside, they covered M3's trace); the truth's sum drawn first, wide and light, so the
      // commanded thrust, which it follows closely, shows on top of it rather than under it.
      g << preamble(n.png, 1000, 800, rep.duration_s) << "set key outside right top\nset rmargin 34\nset multiplot layout " << (have_truth ? 2 : 1)
        << ",1 title '" << title << ": thrust and rotor forces'\nset ylabel 'thrust [N]'\nplot ";
      if (have_truth) {
        g << quoted(truth_csv) << " skip 1 using 1:9 with lines lw 4 lc rgb '#f4a6a6' title 'sum of rotor forces (truth)'";
      }
      if (have_commands) {
        g << (have_truth ? ", " : "") << quoted(commands_csv) << " skip 1 using 1:4 with steps lw 1 lc rgb '#1f4e9c' title 'commanded thrust'";
      }
      g << "\n";
      if (have_truth) {
        g << "set ylabel 'rotor force [N]'\nplot " << quoted(truth_csv) << " skip 1 using 1:5 with lines title 'M1', "
          << "'' skip 1 using 1:6 with lines title 'M2', '' skip 1 using 1:7 with lines title 'M3', "
          << "'' skip 1 using 1:8 with lines title 'M4'\n";
      }
      g << "unset multiplot\n";
      w.draw(n, g.str());
    }
  }
  {
    FigureNote n{p + "energy.png", title + ": energy over time, bouncing against the steady hover's rate", {energy_csv}, ""};
    if (v.energy.empty()) {
      w.omit(n, "no emulator truth recorded (the energy meters are the emulator's)");
    } else {
      bool compared = false;
      for (const auto& b : v.bounces) compared = compared || b.against_hover.has_value();
      std::ostringstream g;
      g << preamble(n.png, 900, 1100, rep.duration_s) << "set key outside right top\nset multiplot layout 3,1 title '" << title
        << ": energy (the dashed line spends at the steady hover rate from the first drop)'\n";
      // Columns of energy.csv: t, sum, norm, hover sum, hover norm, j, hover j.
      const auto panel = [&](int col, int hover_col, const char* ylabel) {
        g << "set ylabel '" << ylabel << "'\nplot " << quoted(energy_csv) << " skip 1 using 1:" << col
          << " with lines lw 2 lc rgb '#1f77b4' title 'flown'";
        if (compared) g << ", '' skip 1 using 1:" << hover_col << " with lines dt 2 lw 2 lc rgb '#d62728' title 'hovering instead'";
        g << "\n";
      };
      panel(2, 4, "eq. 7: integral of sum f_i [N s]");
      panel(3, 5, "integral of |f| [N s]");
      panel(6, 7, "rotor power model [J]");
      g << "unset multiplot\n";
      w.draw(n, g.str());
    }
  }
  {
    FigureNote n{p + "latency.png", title + ": end-to-end latency histogram (mocap frame to CRTP packet)", {latency_csv}, ""};
    if (v.latency.samples == 0) {
      w.omit(n, "no radio status with latencies recorded");
    } else {
      std::ostringstream g;
      g << preamble(n.png, 900, 500, 0.0) << "set xrange [0:*]\nset yrange [0:*]\nset xlabel 'end-to-end latency [us]'\nset ylabel 'commands'\nset key off\n"
        << "set style fill solid 0.6 border -1\nset boxwidth " << v.latency_histogram.bin_width_us << " absolute\n"
        << "set title '" << title << ": " << v.latency.samples << " commands, p50 " << v.latency.p50_us << " us, p99 "
        << v.latency.p99_us << " us, max " << v.latency.max_us << " us'\n"
        << "plot " << quoted(latency_csv) << " skip 1 using (($1+$2)/2):3 with boxes lc rgb '#1f77b4'\n";
      w.draw(n, g.str());
    }
  }
}

}  // namespace

ReportFigures write_report_figures(const std::filesystem::path& dir, const FlightReport& report, const Recording& recording) {
  ReportFigures out;
  FigureWriter w(dir, out);
  for (const VehicleReport& v : report.vehicles) vehicle_figures(w, report, recording, v);
  return out;
}

}  // namespace pogo::cli
