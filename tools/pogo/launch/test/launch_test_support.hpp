#pragma once
// Helpers for the launch tests: temporary folders, graphs from YAML text, running the supervisor with
// its output captured in files (in this process, or in a forked launcher that can be signalled), and
// checking that processes are gone.

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "pogo/launch/launch_file.hpp"
#include "pogo/launch/process_supervisor.hpp"
#include "pogo/test_support/child_process.hpp"
#include "pogo/test_support/temp_dir.hpp"

namespace pogo::launch::test {

using Clock = std::chrono::steady_clock;

inline double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

using pogo::test_support::read_text;
using pogo::test_support::TempDir;
using pogo::test_support::wait_exit;
using pogo::test_support::wait_until;
using pogo::test_support::write_text;

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

inline int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

inline Graph graph_of(const std::string& yaml, const std::filesystem::path& dir = "/tmp",
                      const std::vector<std::string>& only = {}, const std::vector<std::string>& skip = {}) {
  return select_graph(parse_launch_file(yaml, "test.yaml", dir), only, skip, "");
}

struct Captured {
  RunResult result;
  std::string out, err;
  double seconds = 0.0;
};

/// Runs the graph in this process; with `same_file` stdout and stderr go to one file (in `out`).
inline Captured run_captured(const Graph& g, RunOptions o = {}, bool same_file = false) {
  TempDir d;
  const int out = ::open(d.file("out").c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const int err = same_file ? out : ::open(d.file("err").c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  o.out_fd = out;
  o.err_fd = err;
  Captured c;
  const auto t0 = Clock::now();
  c.result = run(g, o);
  c.seconds = since(t0);
  ::close(out);
  if (!same_file) ::close(err);
  c.out = read_text(d.file("out"));
  if (!same_file) c.err = read_text(d.file("err"));
  return c;
}

/// A launcher in a forked process, so that it can be signalled or killed; output in dir/out, dir/err.
inline pid_t fork_launcher(const Graph& g, const TempDir& dir, RunOptions o = {}) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    o.out_fd = ::open(dir.file("out").c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    o.err_fd = ::open(dir.file("err").c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    int code = 99;
    try {
      code = run(g, o).exit_code;
    } catch (...) {
    }
    ::_exit(code);
  }
  return pid;
}

/// True while the process exists and is not a zombie.
inline bool alive(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), {});
  const auto paren = stat.rfind(')');
  if (paren == std::string::npos || paren + 2 >= stat.size()) return false;
  const char state = stat[paren + 2];
  return state != 'Z' && state != 'X';
}

/// Every "pid=N" the children printed.
inline std::vector<pid_t> pids_in(const std::string& text) {
  std::vector<pid_t> out;
  static const std::regex re("pid=([0-9]+)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it) {
    out.push_back(static_cast<pid_t>(std::stol((*it)[1].str())));
  }
  return out;
}

}  // namespace pogo::launch::test
