// pogo_bench_scale: the figures of the benchmark of scale (bench_scale.sh runs the fleets and calls this).
//   report   one fleet size's figures from the radio bridge's hop trace and the processes' CPU times: one JSON line
//   table    the table of every size (a results file of those JSON lines) and the figure of cost and latency against N
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <fstream>
#include <iostream>
#include <sstream>

#include "pogo/figures/plot.hpp"
#include "scale_figures.hpp"

namespace {

using pogo::bench::ProcessCpu;

// "NAME UTIME STIME" per line, in clock ticks (/proc/PID/stat fields 14 and 15).
std::map<std::string, double> read_cpu(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  const double tick_s = 1.0 / static_cast<double>(::sysconf(_SC_CLK_TCK));
  std::map<std::string, double> out;
  std::string name;
  long long user = 0, system = 0;
  while (in >> name >> user >> system) out[name] += tick_s * static_cast<double>(user + system);
  return out;
}

void draw(const std::vector<pogo::bench::ScaleFigures>& runs, const std::string& png) {
  const std::string data = png + ".dat";
  {
    std::ofstream d(data);
    d << "# vehicles graph_cpu_percent e2e_p50_ms e2e_p99_ms last_p50_ms last_p99_ms\n";
    for (const auto& f : runs) {
      d << f.vehicles << ' ' << f.graph_cpu_percent << ' ' << 1e-3 * f.end_to_end.p50_us << ' ' << 1e-3 * f.end_to_end.p99_us << ' '
        << 1e-3 * f.last_of_frame.p50_us << ' ' << 1e-3 * f.last_of_frame.p99_us << '\n';
    }
  }
  std::ostringstream s;
  s << "set terminal pngcairo size 1100,450 font ',10'\nset output '" << png << "'\n"
    << "set multiplot layout 1,2 title 'PogoDrone graph against the fleet size (emulated, one host, 2 cores; deploy/pogo bench-scale)'\n"
    << "set key outside bottom center horizontal\nset grid\nset xlabel 'vehicles'\n"
    << "set ylabel 'CPU [% of one core]'\nset yrange [0:*]\nset title 'cost: the graph''s processes together'\n"
    << "plot [] [0:200] '" << data << "' using 1:2 with linespoints title 'graph CPU', 100 with lines dashtype 2 title 'one core'\n"
    << "set ylabel 'latency [ms]'\nset yrange [0:*]\nset title 'mocap frame at the bridge -> CRTP packet out'\n"
    << "plot '" << data << "' using 1:3 with linespoints title 'end to end p50', '' using 1:4 with linespoints title 'end to end p99', "
    << "'' using 1:5 with linespoints title 'last command of a frame p50', '' using 1:6 with linespoints title 'last p99'\n"
    << "unset multiplot\n";
  pogo::cli::run_gnuplot(s.str());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The benchmark of scale's figures", "pogo_bench_scale"};
  app.require_subcommand(1);
  pogo::bench::ScaleInput in;
  std::string trace, cpu_start, cpu_end, results, figure;
  CLI::App* report = app.add_subcommand("report", "one fleet size's figures, as a JSON line");
  report->add_option("--vehicles", in.vehicles)->required();
  report->add_option("--trace", trace, "the radio bridge's hop trace")->required();
  report->add_option("--cpu-start", cpu_start)->required();
  report->add_option("--cpu-end", cpu_end)->required();
  report->add_option("--from-ns", in.from_ns)->required();
  report->add_option("--to-ns", in.to_ns)->required();
  report->add_option("--tool", in.tool, "the flying tool's name in the CPU files (not part of the graph)")->required();
  report->add_option("--flown", in.flown, "vehicles that flew the whole mission")->required();
  CLI::App* table = app.add_subcommand("table", "the table of every size, and the figure");
  table->add_option("--results", results, "one JSON line per fleet size")->required();
  table->add_option("--figure", figure, "PNG to draw (gnuplot)");
  CLI11_PARSE(app, argc, argv);
  try {
    if (report->parsed()) {
      const auto rows = pogo::service::read_hop_trace(trace);
      if (!rows) throw std::runtime_error(rows.error().message);
      const auto a = read_cpu(cpu_start), b = read_cpu(cpu_end);
      for (const auto& [name, end_s] : b) {
        const auto it = a.find(name);
        in.cpu.push_back(ProcessCpu{name, it == a.end() ? 0.0 : it->second, end_s});
      }
      std::cout << pogo::bench::to_json(pogo::bench::scale_figures(in, *rows)).dump() << "\n";
      return 0;
    }
    std::ifstream r(results);
    if (!r) throw std::runtime_error("cannot read " + results);
    std::vector<pogo::bench::ScaleFigures> runs;
    for (std::string line; std::getline(r, line);) {
      if (!line.empty()) runs.push_back(pogo::bench::scale_figures_from_json(nlohmann::json::parse(line)));
    }
    std::cout << pogo::bench::format_scale_table(runs);
    if (!figure.empty()) draw(runs, figure);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "pogo_bench_scale: " << e.what() << "\n";
    return 1;
  }
}
