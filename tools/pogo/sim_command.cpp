#include <iomanip>
#include <iostream>
#include <sstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "pogo/figures/series_csv.hpp"
#include "pogo/sim/convergence.hpp"
#include "pogo/sim/run.hpp"
#include "pogo/sim/study_params.hpp"

namespace pogo::cli {
namespace {

struct SimArgs {
  std::string model = "planar";
  std::string mode = "bounce";
  std::string contact = "paper";
  std::string params_file;
  std::vector<std::string> overrides;
  std::uint64_t seed = 0;
  double t_final_s = 0.0;
  std::string integrator;
  std::string csv;
  bool check_convergence = false;
};

/// A number as YAML reads it back bit for bit.
std::string exact(double v) {
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}

}  // namespace

Runner add_sim_command(CLI::App& app) {
  auto args = std::make_shared<SimArgs>();
  CLI::App* sub = app.add_subcommand("sim", "Run one closed-loop simulation and print a line of JSON");
  sub->add_option("--model", args->model, "planar (the paper's study) or 3d (Crazyflie 2.1 + pogo)")
      ->check(CLI::IsMember({"planar", "3d"}));
  sub->add_option("--mode", args->mode, "hover or bounce")->check(CLI::IsMember({"hover", "bounce"}));
  sub->add_option("--contact", args->contact, "paper (physical contact) or notebook (the authors' simulator; planar)")
      ->check(CLI::IsMember({"paper", "notebook"}));
  sub->add_option("--params", args->params_file, "parameter file (default: deploy/params/ for the model)");
  sub->add_option("--param", args->overrides, "override KEY=VALUE, e.g. pogo.spring_k_npm=300 (repeatable)");
  sub->add_option("--seed", args->seed, "noise seed");
  sub->add_option("--t-final", args->t_final_s, "simulated time [s] (default: the file's scenario.t_final_s)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--integrator", args->integrator, "euler or rk4 (default: the file's)")
      ->check(CLI::IsMember({"euler", "rk4"}));
  sub->add_option("--csv", args->csv, "write the time series to this CSV file");
  sub->add_flag("--check-convergence", args->check_convergence,
                "also run at half the step and report each energy's relative change (converged: within 0.1 %)");

  return [args] {
    const bool planar = args->model == "planar";
    const std::filesystem::path file = args->params_file.empty()
        ? sim::params_dir() / (planar ? "planar_study.yaml" : "crazyflie21_pogo.yaml")
        : std::filesystem::path(args->params_file);
    // The file with the command line's changes; `dt_s` > 0 also sets the step (the half-step rerun).
    const auto load = [&](double dt_s) {
      config::ParamFile p = config::ParamFile::load(file);
      p.set_all(args->overrides);
      if (args->t_final_s > 0.0) p.set("scenario.t_final_s=" + exact(args->t_final_s));
      if (!args->integrator.empty()) p.set("scenario.integrator=" + args->integrator);
      if (dt_s > 0.0) p.set("scenario.dt_s=" + exact(dt_s));
      return p;
    };
    const config::ParamFile params = load(0.0);

    sim::RunOptions o;
    o.mode = args->mode == "hover" ? sim::Mode::kHover : sim::Mode::kBounce;
    o.contact = args->contact == "notebook" ? control::Variant::kNotebook : control::Variant::kPaper;
    o.seed = args->seed;
    o.record = !args->csv.empty();
    const auto run = [&](const config::ParamFile& p) {
      return planar ? sim::run_planar(sim::load_planar_study(p), o) : sim::run_quad(sim::load_quad_study(p), o);
    };
    const sim::RunResult r = run(params);
    if (o.record) write_series_csv(args->csv, r);

    nlohmann::ordered_json j;
    j["model"] = args->model;
    j["mode"] = args->mode;
    j["contact"] = args->contact;
    j["seed"] = args->seed;
    j["t_final_s"] = r.t_final_s;
    j["energy_sum"] = r.energy_sum_newton_s;
    j["energy_norm"] = r.energy_norm_newton_s;
    j["bounces"] = r.bounces;
    j["touchdowns"] = r.touchdowns;
    j["hard_stops"] = r.hard_stops;
    j["max_compression_m"] = r.max_compression_m;
    j["position_error_m"] = r.position_error_m;
    j["crashed"] = r.crashed;
    if (args->check_convergence) {
      const double dt_s = planar ? sim::load_planar_study(params).scenario.dt_s : sim::load_quad_study(params).scenario.dt_s;
      o.record = false;
      const sim::Convergence c = sim::compare_runs(dt_s, r, run(load(dt_s / 2.0)));
      nlohmann::ordered_json cj;
      cj["dt_s"] = c.dt_s;
      for (const sim::EnergyChange& e : c.energies) {
        cj[e.name] = {{"at_dt", e.at_dt}, {"at_half_dt", e.at_half_dt}, {"relative_change", e.relative_change}};
      }
      cj["bounces"] = {c.bounces_at_dt, c.bounces_at_half_dt};
      cj["criterion"] = "every energy within 0.1 % on halving dt";
      cj["converged"] = c.converged();
      j["convergence"] = cj;
    }
    std::cout << j.dump() << std::endl;
    return 0;
  };
}

}  // namespace pogo::cli
