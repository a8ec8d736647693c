#pragma once
// Launch files for `pogo launch FILE.yaml`: the process graph to start and supervise.
//
// The file is YAML, validated like the parameter files: a missing, unknown, negative or malformed key
// is an error that names the file and the key, e.g.
//   demo.yaml: key 'processes[talker].restart': must be one of never, on-failure, always, got 'often'
// (a process is named processes[NAME] once its name is read, processes[INDEX] before, from 0).
//
//   include: FILE                optional. Another launch file (relative to this one's folder) that this one
//                                builds on, so that related graphs share one description: the included
//                                file must be valid on its own (its errors name it); this file's keys then go
//                                over it. graph, grace_period_s and domain replace the included ones; env is
//                                merged (this file's values win); a processes entry with the name of an
//                                included process replaces only the keys it gives (start_after whole), an
//                                entry with a new name is added at the end; "./" paths resolve against the
//                                folder of the file they are written in. Includes nest, at most 8 deep.
//   remove: [NAME, ...]          optional, only with include: included processes left out of this graph.
//   graph: NAME                  required (or from the include). Name of the graph, shown in the [launch]
//                                messages.
//   grace_period_s: 5            optional, >= 0, default 5. On stop every child's process group gets
//                                SIGINT, SIGTERM after half of it, SIGKILL when it has passed.
//                                `pogo launch --grace S` overrides it.
//   domain: N                    optional, 0..232. The graph's identity: its DDS domain, and the offset of
//                                its ports. `pogo launch --domain N` overrides it; without either, the
//                                launcher's $POGO_DOMAIN, else 0. Every process gets POGO_DOMAIN=N, which
//                                every service and tool honours, and in command elements $(domain)
//                                becomes N and $(port BASE) becomes BASE + 128 N (kPortsPerDomain), so two
//                                graphs run side by side on one host with one option. $(runs) becomes
//                                the folder for recordings: $POGO_RUNS_DIR, else runs/ in the launcher's
//                                working directory. An unknown $(...) is an error naming the element.
//                                Every started process also gets POGO_GRAPH_PROCESSES, the names of the
//                                processes the graph starts (after --only and --skip), space-separated.
//   env: {KEY: VALUE, ...}       optional. Added to the environment of every process (over the
//                                launcher's own). Values are taken as written (7400 -> "7400").
//   hosts:                       optional: the graph spread over several hosts, each started with
//     NAME: {address: A.B.C.D}   `pogo launch FILE --host NAME`. Every process then names its host, and the
//                                participants discover each other through Fast DDS Discovery Servers
//                                (below) over UDP unicast on the hosts' addresses: no multicast, no
//                                loopback-only profile. Each host's participant profiles are generated from
//                                this file and the shipped deploy/dds/profiles.xml (host_profile.hpp), and
//                                every process of the host gets POGO_DDS_PROFILES pointing at them. Host
//                                names are like process names; addresses are IPv4, distinct.
//   discovery:                   required with hosts, else not allowed.
//     servers: [HOST, ...]       1 to 4 hosts, distinct, each running one discovery server (Debian's
//                                fast-discovery-server, started by `pogo launch --host` on that host as the
//                                process discovery-server-N): the first a SERVER, the others BACKUPs
//                                (servers that keep their discovery data on disk and resume it after a
//                                restart). Every participant is a client of all of them, so the graph keeps
//                                discovering while any one is up.
//     port: 11811                optional, 1..65535, default 11811: the servers' UDP port, + 128 N in domain N.
//     peers: true                instead of servers and port: no discovery server; every participant sends its
//                                announcements to every host's address (unicast initial peers, Fast DDS's simple
//                                discovery; up to 32 participants per host, tools included: the transport's
//                                maxInitialPeersRange), still nothing multicast. What a graph secured with DDS Security
//                                uses (`pogo --secure DIR launch FILE --host NAME`): Fast DDS 2.9's discovery
//                                servers are not secured participants (secure servers came in Fast DDS 2.10).
//   processes:                   required, a non-empty list; started in file order, subject to
//                                start_after. Each entry:
//     - name: NAME               required, unique, [A-Za-z0-9_][A-Za-z0-9_.-]*, not "launch". The output
//                                prefix "[NAME] " and the name for --only/--skip/--set.
//       command: [EXE, ARG, ...] required, non-empty list of strings, no shell. EXE without a '/' is
//                                looked up in the folder of the running `pogo` binary (build/bin), then
//                                in PATH. Any element (EXE or ARG) that starts with "./" is resolved
//                                against the launch file's folder, so "./params/x.yaml" next to the
//                                file works from any working directory; other relative paths are
//                                left to the child, whose working directory is the launcher's.
//       host: NAME               required with hosts:, else not allowed: where the process runs.
//       enabled: true            optional, default true. false: the entry is parsed and validated
//                                (but its executable is not looked up) and it is not started. The
//                                place for processes that are not ready yet, e.g. the recorder:
//                                  - {name: recorder, command: [pogo_recorder, --out, ./runs], enabled: false}
//       env: {KEY: VALUE, ...}   optional. Added over the graph's env for this process.
//       required: false          optional, default false. A required process that fails for good
//                                (exits non-zero or is killed by a signal, no restarts left) stops the
//                                graph and `pogo launch` exits 1 naming it; one that exits 0 for good
//                                ends the graph with exit 0. A process that is not required is only
//                                reported when it ends.
//       restart: never           optional: never (default), on-failure (after a non-zero exit or a
//                                signal) or always (after any exit).
//       max_restarts: N          optional, whole number >= 0, default: no limit. Only with restart
//                                on-failure or always. The process runs at most N + 1 times.
//       restart_delay_s: 1       optional, >= 0, default 1. Only with restart on-failure or always.
//       start_after:             optional. Start only once another process is ready, then wait:
//         process: NAME          required: a process of this file, not itself, no cycles. "Ready"
//                                means its ready_line matched, or it was started if it has none. If
//                                NAME is not started (enabled: false, --only, --skip) there is nothing
//                                to wait for; if it ends for good before it is ready, this process
//                                never starts (a required one then fails the graph).
//         delay_s: 0             optional, >= 0, default 0: seconds to wait after NAME is ready.
//       ready_line: REGEX        optional. ECMAScript regular expression searched in every stdout and
//                                stderr line; the first match in a run marks the process ready.
//
// Command line edits (see pogo launch --help): --only NAME / --skip NAME choose the processes to start
// (names must exist; a disabled process cannot be chosen), --set NAME.args+=VALUE appends one argument
// to NAME's command (not "./"-resolved: it is relative to the caller's working directory). In command
// elements, $(address HOST) becomes that host's address (with hosts:).

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "pogo/config/param_file.hpp"

namespace pogo::launch {

enum class Restart { kNever, kOnFailure, kAlways };

struct StartAfter {
  std::string process;
  double delay_s = 0.0;
};

struct ProcessSpec {
  std::string name;
  std::string host;                                      ///< with hosts: where it runs; empty otherwise
  std::vector<std::string> command;                      ///< "./" elements already resolved
  std::vector<std::pair<std::string, std::string>> env;  ///< the graph's env, then the process's
  bool enabled = true;
  bool required = false;
  Restart restart = Restart::kNever;
  std::optional<int> max_restarts;  ///< empty: no limit
  double restart_delay_s = 1.0;
  std::optional<StartAfter> start_after;
  std::optional<std::string> ready_line;
  std::filesystem::path working_dir;  ///< empty: the launcher's (not a file key: the launcher's own processes)
};

inline constexpr int kMaxDomain = 232;
/// Ports of graph N are the shipped ports + N * kPortsPerDomain: room for 128 vehicles' CRTP ports.
inline constexpr int kPortsPerDomain = 128;

struct Host {
  std::string name;
  std::string address;  ///< IPv4, dotted
};

struct Discovery {
  /// peers: true: no servers; every participant finds the others at every host's address (Fast DDS's simple discovery
  /// over unicast initial peers). The one kind a secured graph can use: Fast DDS 2.9's Discovery Servers cannot be.
  bool peers = false;
  std::vector<std::string> servers;  ///< host names: the first a SERVER, the others BACKUPs (empty with peers)
  int port = 11811;                  ///< before the domain's offset
};

struct LaunchFile {
  std::string graph;
  std::vector<Host> hosts;            ///< empty: one host, the loopback-only profile
  std::optional<Discovery> discovery; ///< with hosts
  std::optional<int> domain;  ///< the file's domain key
  std::string file;           ///< the name used in error messages
  std::filesystem::path dir;  ///< absolute folder that "./" paths resolve against
  double grace_period_s = 5.0;
  std::vector<ProcessSpec> processes;  ///< file order, disabled ones included

  const ProcessSpec* find(std::string_view name) const;
  ProcessSpec* find(std::string_view name);
  const Host* host(std::string_view name) const;
};

/// Validates launch-file text; `name` is used in errors, `dir` is the folder "./" paths resolve against.
/// Every error is a config::ParamError naming the file and the key.
LaunchFile parse_launch_file(std::string_view yaml, const std::string& name, const std::filesystem::path& dir);
/// Reads and validates a launch file; "./" paths resolve against its folder.
LaunchFile load_launch_file(const std::filesystem::path& path);

/// BASE + kPortsPerDomain * domain.
int port_for(int base, int domain);

/// Gives the graph its identity: substitutes $(domain), $(port BASE) and $(runs) (the folder for recordings)
/// in every command element and adds POGO_DOMAIN to every process's environment. Throws ParamError naming
/// the element for an unknown substitution or a port out of range.
void apply_identity(LaunchFile& file, int domain, const std::filesystem::path& runs_dir = "runs");

/// Applies one `--set NAME.args+=VALUE`. Throws std::invalid_argument on a bad form or unknown NAME.
void apply_set(LaunchFile& file, std::string_view assignment);

/// The graph that is actually started: the selected processes with their executables resolved.
struct Graph {
  std::string name;
  std::string id;  ///< this run's graph id (kGraphIdVariable of every process), for the log; empty when not given
  std::string file;
  double grace_period_s = 5.0;
  std::vector<ProcessSpec> processes;
  std::vector<std::string> not_started;  ///< disabled or deselected, for the log
};

/// Set in every started process's environment: the names of the processes the graph starts, space-separated.
inline constexpr std::string_view kGraphProcessesVariable = "POGO_GRAPH_PROCESSES";
/// Set by pogo launch in every started process's environment, the same across restarts: the run of the graph, which keys
/// the state its processes leave on disk (config::GraphIdentity).
inline constexpr std::string_view kGraphIdVariable = "POGO_GRAPH_ID";
/// Set in every started process's environment: its own name in the launch file (the services' status instance).
inline constexpr std::string_view kProcessNameVariable = "POGO_PROCESS_NAME";

/// Chooses the enabled processes (all, or those in `only`, minus those in `skip`; with `host`, only that host's) and
/// resolves their executables (see resolve_executable), and gives each kProcessNameVariable and kGraphProcessesVariable (with hosts: the
/// processes the whole graph starts on every host, so that a process waiting for its readers waits for those on other
/// hosts too). Throws std::invalid_argument for names that do not exist, name a disabled process or leave nothing to
/// start, or for a host the file does not have (or a host given for a file without hosts, or none for one with them),
/// ParamError for an executable that is not found.
Graph select_graph(const LaunchFile& file, const std::vector<std::string>& only, const std::vector<std::string>& skip,
                   const std::filesystem::path& first_dir, const std::string& host = {});

/// `exe` with a '/' is returned as it is; otherwise the first executable regular file named `exe` in
/// `first_dir`, then in the folders of PATH. Empty if there is none.
std::string resolve_executable(const std::string& exe, const std::filesystem::path& first_dir);

}  // namespace pogo::launch
