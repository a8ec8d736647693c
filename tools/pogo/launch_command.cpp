// pogo launch FILE.yaml: start the process graph a launch file describes and supervise it.
// The file format is documented in launch/include/pogo/launch/launch_file.hpp, the supervisor's
// behaviour (output, restarts, stopping, exit codes) in launch/include/pogo/launch/process_supervisor.hpp.
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include "pogo/config/install_paths.hpp"
#include "pogo/dds/participant.hpp"
#include "pogo/launch/launch_file.hpp"
#include "pogo/launch/process_supervisor.hpp"

namespace pogo::cli {
namespace {

struct LaunchArgs {
  std::string file;
  std::vector<std::string> only;
  std::vector<std::string> skip;
  std::vector<std::string> sets;
  double duration_s = 0.0;
  double grace_s = -1.0;
  std::string color = "auto";
  int domain = -1;
};

bool use_color(const std::string& mode, int fd) {
  if (mode != "auto") return mode == "always";
  const char* term = std::getenv("TERM");
  return ::isatty(fd) && !std::getenv("NO_COLOR") && !(term && std::strcmp(term, "dumb") == 0);
}

}  // namespace

Runner add_launch_command(CLI::App& app) {
  auto args = std::make_shared<LaunchArgs>();
  CLI::App* sub = app.add_subcommand("launch", "Start the process graph a launch file describes and supervise it");
  sub->add_option("file", args->file, "launch file (YAML)")->required();
  sub->add_option("--only", args->only, "start only this process (repeatable, or NAME,NAME)")
      ->delimiter(',')
      ->allow_extra_args(false);
  sub->add_option("--skip", args->skip, "do not start this process (repeatable, or NAME,NAME)")
      ->delimiter(',')
      ->allow_extra_args(false);
  sub->add_option("--set", args->sets, "NAME.args+=VALUE: append one argument to NAME's command (repeatable)")
      ->allow_extra_args(false);
  sub->add_option("--duration", args->duration_s, "stop the graph cleanly after S seconds")
      ->check(CLI::PositiveNumber);
  sub->add_option("--grace", args->grace_s,
                  "seconds from SIGINT to SIGKILL when stopping (SIGTERM at half; default: the file's "
                  "grace_period_s, else 5)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--domain", args->domain,
                  "the graph's DDS domain and port offset (default: the file's domain, else $POGO_DOMAIN, else 0)")
      ->check(CLI::Range(0, 232));
  sub->add_option("--color", args->color, "colour the [name] prefixes: auto (when a terminal), always, never")
      ->check(CLI::IsMember({"auto", "always", "never"}));
  sub->footer(
      "Each child's output lines are prefixed with [name]; the launcher's own lines with [launch] (stderr).\n"
      "Exit codes: 0 when the graph ended or was stopped (SIGTERM, SIGHUP, --duration), 130 after SIGINT,\n"
      "1 when a required process failed, 2 for a bad launch file or command line.");

  return [args] {
    launch::LaunchFile file = launch::load_launch_file(args->file);
    for (const auto& s : args->sets) launch::apply_set(file, s);
    const int domain = args->domain >= 0 ? args->domain : file.domain ? *file.domain : dds::resolve_domain(dds::kDomainFromEnvironment);
    const char* runs = std::getenv("POGO_RUNS_DIR");
    launch::apply_identity(file, domain, runs != nullptr && *runs != '\0' ? std::filesystem::path(runs) : std::filesystem::absolute("runs"));
    const launch::Graph graph = launch::select_graph(file, args->only, args->skip, config::executable_dir());
    launch::RunOptions o;
    o.duration_s = args->duration_s;
    if (args->grace_s >= 0.0) o.grace_period_s = args->grace_s;
    o.color_out = use_color(args->color, 1);
    o.color_err = use_color(args->color, 2);
    o.shm_dir = "/dev/shm";  // Fast DDS's shared-memory transport keeps its segments there
    const launch::RunResult r = launch::run(graph, o);
    if (!r.error.empty()) throw std::runtime_error(r.error);
    return r.exit_code;
  };
}

}  // namespace pogo::cli
