#pragma once
// The supervisor behind `pogo launch`: starts a Graph (launch_file.hpp) and watches it until it ends.
//
// - Every child runs in its own process group with PR_SET_PDEATHSIG = SIGKILL and stdin on /dev/null.
//   A small sentinel process (own process group, ignores the usual signals) holds a pipe from the
//   launcher; if the launcher dies, even by SIGKILL, the sentinel SIGKILLs every child's process group,
//   so grandchildren that PDEATHSIG does not reach are not left behind either. The launcher is a child
//   subreaper, and when a child exits, what is left of its process group is SIGKILLed.
// - Output: every stdout line of a child goes to out_fd as "[name] line", stderr lines to err_fd; the
//   names are padded to one width, optionally coloured. A line is written only when complete (one
//   write per line, from one thread), so lines of different children never mix; a partial last line
//   is written when the stream closes, and a line longer than 16 KiB is cut into pieces of 16 KiB.
//   The launcher's own messages go to err_fd as "[launch] ...".
// - Restarts follow the process's restart, max_restarts and restart_delay_s. A required process that
//   fails for good stops the graph (exit 1, RunResult::error names it); one that exits 0 for good
//   ends it (exit 0). The graph also ends, with exit 0, when every process has ended for good.
// - Stopping (SIGINT, SIGTERM or SIGHUP to the launcher, --duration, a required process ending):
//   processes not started yet are cancelled, every running child's group gets SIGINT, then SIGTERM
//   after half the grace period, SIGKILL when it has passed; a second signal skips to the next step.
//   The exit code is 130 after SIGINT, 0 after SIGTERM, SIGHUP or --duration, unless a required process
//   had failed first (1).
// - A child killed by a signal cannot remove its Fast DDS shared-memory segment (about 0.5 MB in /dev/shm, never
//   reused): at start, after such a death and at the end, the segments that no living process holds are removed
//   (RunOptions::shm_dir; pogo/dds/shm_segments.hpp) and the launcher says how many.

#include <optional>
#include <string>

#include "pogo/launch/launch_file.hpp"

namespace pogo::launch {

struct RunOptions {
  double duration_s = 0.0;               ///< > 0: stop the graph cleanly after this many seconds
  std::optional<double> grace_period_s;  ///< overrides the file's grace_period_s
  int out_fd = 1;
  int err_fd = 2;
  bool color_out = false;  ///< ANSI colours for the prefixes on out_fd
  bool color_err = false;  ///< ... and on err_fd
  std::string shm_dir;     ///< where dead participants' shared-memory segments are removed from; empty: nowhere
};

struct RunResult {
  int exit_code = 0;  ///< 0, 1 (a required process failed or could not start) or 130 (SIGINT)
  std::string error;  ///< with exit code 1: which required process failed, and how
};

/// Runs the graph until it ends. Installs handlers for SIGINT, SIGTERM, SIGHUP, SIGCHLD (and ignores
/// SIGPIPE) for its duration and restores the previous ones before it returns; reaps every child of
/// the calling process meanwhile, so call it from a process that has no other children to wait for.
/// File descriptors 0-2, if closed, are opened on /dev/null first.
RunResult run(const Graph& graph, const RunOptions& options);

/// "exit code 3" or "killed by signal SIGKILL" for a wait status.
std::string describe_wait_status(int status);

}  // namespace pogo::launch
