// pogo mission: flies the demo through a running graph (hover, bounce, land) and reports what the
// paper measures: bounces, energy in both metrics and in joules against hovering for the same time, the hover's
// position RMS error, the end-to-end latency from mocap frame to CRTP packet, and the battery. On the emulator the
// vehicle is seen through the truth (with the telemetry's energy beside it); on a lab graph through its estimated
// state and its own motor PWM (pogo/flight/vehicle_feed.hpp).
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <thread>

#include "commands.hpp"
#include "pogo/dds/graph_clock.hpp"
#include "pogo/flight/fleet_inputs.hpp"
#include "pogo/flight/fleet_vehicles.hpp"
#include "pogo/flight/flight_session.hpp"
#include "pogo/report/fleet_summary.hpp"
#include "pogo/flight/summary_json.hpp"
#include "pogo/flight/vehicle_params.hpp"
#include "pogo/fleet/fleet.hpp"

namespace pogo::cli {
namespace {

struct MissionArgs {
  int vehicle = 1;
  std::string vehicles;  ///< a fleet: "all" or "1,2,5-9"; empty: the one --vehicle
  std::vector<double> at_m{0.0, 0.0};  ///< x, y of the hover and bounce goal
  double height_m = 0.3;
  double hover_s = 8.0;
  int bounces = 5;
  int domain = dds::kDomainFromEnvironment;
  double timeout_s = 120.0;
  double stall_s = 1.0;
  std::string source = "auto";
  std::string vehicle_params;
  std::string fleet;  ///< a fleet description: each vehicle flies above its spot in it (not above its stand)
};

flight::SessionOptions mission_session(const MissionArgs& a, int vehicle) {
  flight::SessionOptions o = flight::session_options(a.vehicle_params, a.source);
  o.vehicle = vehicle;
  o.timeout_s = a.timeout_s;
  o.stall_s = a.stall_s;
  o.tool = "pogo mission";
  return o;
}

std::string report_number(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%g", v);
  return b;
}

// who: "mission", or "mission: vehicle N" when a fleet flies.
report::FlightSummary fly_demo(flight::FlightSession& f, const MissionArgs& a, const std::string& who = "mission") {
  const Eigen::Vector3d goal = flight::goal_point(a.at_m, a.height_m);
  report::FlightSummary summary;
  summary.emulated = f.source() == flight::Source::kTruth;
  summary.battery_rest_v = f.feed().battery().rest_v;

  // One write per line: a fleet's sessions print from their own threads.
  std::cerr << who + ": take-off to " + report_number(a.height_m) + " m and hover\n";
  const flight::FlightSample h0 = f.settle_in_hover(goal);
  report::RmsError hover_error;
  flight::FlightSample h1 = h0;
  while (h1.t_s - h0.t_s < a.hover_s) {
    h1 = f.next();
    hover_error.add(h1.r_m - goal);
  }

  std::cerr << who + ": bounce " + std::to_string(a.bounces) + " times\n";
  const int drops_before = f.drops();
  // From the first drop to the start of the drop after the last counted bounce: whole bounce cycles.
  const flight::FlightSample b0 = f.bounce_from_first_drop(goal);
  flight::FlightSample b1 = b0;
  while (f.drops() - drops_before <= a.bounces) b1 = f.next();
  summary.bounces = a.bounces;
  summary.height_m = a.height_m;
  summary.energy = report::compare_energy(h0.energy, h1.energy, b0.energy, b1.energy);
  if (summary.emulated && b0.telemetry_energy && b1.telemetry_energy) {
    summary.telemetry_vs_truth_j = (b1.telemetry_energy->energy_j - b0.telemetry_energy->energy_j) / summary.energy.bounce_j - 1.0;
  }
  summary.hover_rms_error_m = hover_error.rms_m();
  if (b0.touchdowns >= 0) summary.touchdowns = b1.touchdowns - b0.touchdowns;
  if (b0.hard_stops >= 0) summary.hard_stops = b1.hard_stops - b0.hard_stops;
  summary.hover_time_s = h1.t_s - h0.t_s;

  std::cerr << who + ": land\n";
  summary.landing = f.land(goal, 30.0);
  // A second on the ground: the radio's next status window of latencies, and a battery reading at rest.
  f.run_for(1.0);
  summary.latency = report::summarize_latency(f.latencies());
  const flight::BatteryRecord& b = f.feed().battery();
  if (std::isfinite(b.min_loaded_v)) summary.battery_min_loaded_v = b.min_loaded_v;
  summary.battery_end_v = b.rest_v;
  return summary;
}

int fly(const MissionArgs& a) {
  dds::Shutdown::install();
  dds::DdsConfig cfg = dds::tool_config("tool-mission", a.domain);
  dds::Participant participant(cfg);
  const flight::SessionOptions o = mission_session(a, a.vehicle);
  flight::FlightSession f(participant, o);
  std::cerr << "mission: waiting for vehicle " << a.vehicle << "\n";
  try {
    f.start();
    f.make_ready();
    const report::FlightSummary summary = fly_demo(f, a);
    std::printf("\n%s%s\n", report::format_flight_summary(summary).c_str(), flight::summary_json(summary).dump().c_str());
    return 0;
  } catch (const flight::FlightEnded& e) {
    std::cerr << "mission: " << f.land_after_failure(e) << "\n";
    throw std::runtime_error(e.what());  // the tool's error line, last: "pogo: error: <why>", exit 1
  }
}

// Every vehicle of the fleet flies the demo at once, each above its own spot (where it stands), each in its own
// session on one thread of its own; the samples are read once for all (fleet_inputs.hpp). A vehicle whose flight ends
// early is landed as a lone one is, and the others fly on.
int fly_fleet(const MissionArgs& a) {
  dds::Shutdown::install();
  dds::Participant participant(dds::tool_config("tool-mission", a.domain));
  std::vector<int> vehicles = flight::parse_vehicle_list(a.vehicles);
  if (vehicles.empty()) {
    std::cerr << "mission: looking for the graph's vehicles (pogo/state)\n";
    vehicles = flight::discover_vehicles(participant);
    if (vehicles.empty()) throw std::runtime_error("no vehicle's state came: is the graph running (pogo launch)?");
  }
  // Above its spot of the description, or else above where it stands: a vehicle that starts on its stand would bounce
  // on the stand, which holds its foot above the floor the controller expects the spring to meet.
  std::map<int, Eigen::Vector2d> spots;
  if (!a.fleet.empty()) {
    for (const auto& v : fleet::load_fleet(config::ParamFile::load(a.fleet, "fleet description")).vehicles) spots[v.id] = v.spot_m;
    for (const int v : vehicles) {
      if (!spots.count(v)) throw std::invalid_argument("--fleet " + a.fleet + ": vehicle " + std::to_string(v) + " is not in it");
    }
  }
  std::cerr << "mission: flying " << vehicles.size() << " vehicles\n";
  flight::FleetInputs inputs(participant, vehicles);
  std::vector<report::FleetRow> rows(vehicles.size());
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    threads.emplace_back([&, i] {
      report::FleetRow& row = rows[i];
      row.vehicle = vehicles[i];
      const std::string who = "mission: vehicle " + std::to_string(row.vehicle);
      try {
        flight::FlightSession f(participant, inputs.of(row.vehicle), mission_session(a, row.vehicle));
        try {
          f.start();
          f.make_ready();
          MissionArgs mine = a;
          if (const auto spot = spots.find(row.vehicle); spot != spots.end()) {
            mine.at_m = {spot->second.x(), spot->second.y()};
          } else {
            const flight::FlightSample at = f.next();
            mine.at_m = {at.r_m.x(), at.r_m.y()};
          }
          row.flown = fly_demo(f, mine, who);
        } catch (const flight::FlightEnded& e) {
          row.failure = e.what();
          std::cerr << who + ": " + e.what() + "; " + f.land_after_failure(e) + "\n";
        }
      } catch (const std::exception& e) {
        row.failure = e.what();
      }
    });
  }
  for (auto& t : threads) t.join();
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  int failed = 0;
  for (const auto& r : rows) {
    nlohmann::ordered_json v = r.flown ? flight::summary_json(*r.flown) : nlohmann::ordered_json::object();
    v["vehicle"] = r.vehicle;
    if (!r.flown) {
      v["failure"] = r.failure;
      ++failed;
    }
    j.push_back(v);
  }
  std::printf("\n%s%s\n", report::format_fleet_summary(rows).c_str(), nlohmann::ordered_json{{"fleet", j}}.dump().c_str());
  if (failed > 0) throw std::runtime_error(std::to_string(failed) + " of " + std::to_string(rows.size()) + " vehicles did not fly the mission");
  return 0;
}

}  // namespace

static Runner add_mission_command(CLI::App& app) {
  auto a = std::make_shared<MissionArgs>();
  CLI::App* sub = app.add_subcommand("mission", "Fly take-off, hover, bounces and landing through a running graph; print the summary");
  auto* one = sub->add_option("--vehicle", a->vehicle, "vehicle id")->check(CLI::Range(0, 65535))->capture_default_str();
  auto* fleet = sub->add_option("--vehicles", a->vehicles,
                  "a fleet, at once: 'all' (every vehicle whose state comes) or ids such as 1,2,5-9; each flies above its own spot")
      ->excludes(one);
  sub->add_option("--at", a->at_m, "x,y of the hover and bounce goal [m] (the vehicle's own spot when several fly)")
      ->excludes(fleet)
      ->delimiter(',')
      ->expected(2)
      ->check(CLI::Range(-10.0, 10.0))
      ->capture_default_str();
  sub->add_option("--fleet", a->fleet,
                  "with --vehicles: the fleet's description (pogo fleet generate's input); each vehicle flies above its spot in it "
                  "(without: above where it stands, which for a vehicle on its stand is the stand)")
      ->needs(fleet)
      ->check(CLI::ExistingFile);
  sub->add_option("--height", a->height_m, "hover and drop height [m]")->check(CLI::Range(0.1, 2.0))->capture_default_str();
  sub->add_option("--hover-s", a->hover_s, "seconds of steady hover measured")->check(CLI::Range(1.0, 120.0))->capture_default_str();
  sub->add_option("--bounces", a->bounces, "bounces to fly")->check(CLI::Range(1, 100))->capture_default_str();
  sub->add_option("--timeout", a->timeout_s, "give up after S seconds")->check(CLI::PositiveNumber)->capture_default_str();
  sub->add_option("--stall", a->stall_s,
                  "fail when the vehicle's samples stop for S seconds (a service's heartbeat: S + 1.5 s); raise it under a tracer")
      ->check(CLI::Range(0.2, 60.0))
      ->capture_default_str();
  flight::add_source_options(*sub, a->source, a->vehicle_params);
  sub->add_option("--domain", a->domain, "DDS domain id (default: $POGO_DOMAIN, else 0)")->check(CLI::Range(0, 232));
  return [a] { return a->vehicles.empty() ? fly(*a) : fly_fleet(*a); };
}

const VerbRegistration kRegisterMission{60, add_mission_command};  // its place in pogo --help

}  // namespace pogo::cli
