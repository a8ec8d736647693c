// pogo identify: the plant's quantities from recorded flights (pogo/identify/identification.hpp). Reads each
// recording, says what it found in it on a line, fits, and writes DIR/identified.yaml (a plant file), DIR/identified.json
// and a figure per flight of measured against re-simulated height and thrust around its bounces.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "commands.hpp"
#include "pogo/identify/identify_figures.hpp"
#include "pogo/config/param_file.hpp"
#include "pogo/identify/identification.hpp"
#include "pogo/identify/result_files.hpp"
#include "pogo/report/flight_recording.hpp"
#include "pogo/sim/study_params.hpp"

namespace pogo::cli {
namespace {

struct IdentifyArgs {
  std::vector<std::string> files;
  std::string out;
  std::string params;
  int vehicle = 0;
  bool no_telemetry = false;
  double mocap_latency_s = 0.0;
  bool figures = true;
};

void write_file(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp);
    f << text;
    f.close();
    if (!f) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

std::string ms(double s) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(2);
  o << s * 1e3 << " ms";
  return o.str();
}

int identify_run(const IdentifyArgs& a) {
  const std::filesystem::path params = a.params.empty() ? sim::params_dir() / "crazyflie21_pogo.yaml" : std::filesystem::path(a.params);
  const sim::QuadStudy assumed = sim::load_quad_study(config::ParamFile::load(params, "plant parameter file"));
  identify::SeriesOptions options;
  options.use_telemetry = !a.no_telemetry;
  options.assumed_mocap_latency_s = a.mocap_latency_s;
  std::vector<identify::FlightSeries> flights;
  for (std::size_t i = 0; i < a.files.size(); ++i) {
    const report::Recording rec = read_flight_recording(a.files[i]);
    const std::string name = std::filesystem::path(a.files[i]).stem().string();
    const std::vector<report::VehicleId> ids = identify::vehicles_in(rec);
    report::VehicleId vehicle = static_cast<report::VehicleId>(a.vehicle);
    if (a.vehicle == 0) {
      if (ids.size() != 1) {
        throw std::runtime_error(a.files[i] + ": " + std::to_string(ids.size()) + " vehicles have poses; say which with --vehicle");
      }
      vehicle = ids.front();
    }
    identify::FlightSeries s = identify::extract_series(rec, vehicle, name, options, crazyflie::ThrustCurve());
    std::cout << "flight " << i + 1 << "/" << a.files.size() << " " << name << ": vehicle " << vehicle << ", "
              << s.pose_t_s.size() << " poses over " << static_cast<int>(s.pose_t_s.back()) << " s, " << s.command_t_s.size()
              << " commands, " << (s.has_telemetry() ? std::to_string(s.telemetry_t_s.size()) + " motor readings" : std::string("no telemetry"))
              << ", exposure " << (s.exposure_from_source ? "from the mocap's stamps" : "assumed " + ms(a.mocap_latency_s) + " before arrival")
              << (rec.damaged ? " (damaged: " + rec.damage + ")" : std::string()) << std::endl;
    flights.push_back(std::move(s));
  }
  const identify::Identification id = identify::identify(flights, assumed.vehicle);
  for (const identify::FlightAccount& f : id.flights) {
    std::cout << "  " << f.name << ": " << f.bounces << " bounces in " << f.windows << " pieces, link delay "
              << (f.link_delay ? ms(f.link_delay->delay_s) : std::string("unknown (no telemetry)")) << "\n";
  }
  std::error_code ec;
  std::filesystem::create_directories(a.out, ec);
  if (ec) throw std::runtime_error("cannot create " + a.out + ": " + ec.message());
  const std::filesystem::path dir(a.out);
  write_file(dir / "identified.yaml", identify::identified_yaml(assumed, id, params.filename().string()));
  write_file(dir / "identified.json", identify::identified_json(id, params.filename().string()));
  std::cout << "fit: " << id.fit.residuals << " poses in " << id.fit.windows << " pieces (" << id.fit.bounce_windows
            << " bounces, " << id.fit.hard_stops << " on the stop), rms " << id.fit.rms_m * 1e3 << " mm, "
            << id.fit.iterations << " iterations\n"
            << identify::summary_lines(id);
  if (a.figures) {
    for (const std::string& error : write_identify_figures(dir, flights, id)) std::cerr << "pogo identify: " << error << "\n";
  }
  std::cout << "identified: " << (dir / "identified.yaml").string() << ", " << (dir / "identified.json").string() << "\n";
  return 0;
}

}  // namespace

static Runner add_identify_command(CLI::App& app) {
  auto a = std::make_shared<IdentifyArgs>();
  CLI::App* sub = app.add_subcommand(
      "identify", "The plant's parameters from recorded flights (poses, commands, telemetry; never the emulator's truth): "
                  "thrust scale, motor lag, rotor drag, the stick's spring, damping, lengths and stop, with 95 % intervals");
  sub->add_option("FLIGHT", a->files, "recorded flights (.mcap), e.g. pogo experiment heights' flights/*.mcap")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--out", a->out, "folder for identified.yaml, identified.json and the figures")->required();
  sub->add_option("--params", a->params,
                  "the plant file assumed: the fit starts from it and keeps what the flights cannot tell (default: "
                  "deploy/params/crazyflie21_pogo.yaml)")
      ->check(CLI::ExistingFile);
  sub->add_option("--vehicle", a->vehicle, "the vehicle to identify (needed when a recording holds several)")->check(CLI::Range(1, 65535));
  sub->add_flag("--no-telemetry", a->no_telemetry, "ignore the vehicles' telemetry, as a lab that records none (mocap and commands)");
  sub->add_option("--mocap-latency-s", a->mocap_latency_s,
                  "exposure to arrival at the mocap bridge, for poses without the mocap's own exposure stamp")
      ->check(CLI::Range(0.0, 0.5));
  sub->add_flag("!--no-figures", a->figures, "write no figures (no gnuplot needed)");
  return [a] { return identify_run(*a); };
}

const VerbRegistration kRegisterIdentify{137, add_identify_command};  // its place in pogo --help

}  // namespace pogo::cli
