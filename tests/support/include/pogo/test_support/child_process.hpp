#pragma once
// Running a binary as a user would, as a child process with its stdout and stderr in files: its exit
// code, its output, and a chance to signal it while it runs.

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "pogo/test_support/temp_dir.hpp"

namespace pogo::test_support {

struct Child {
  pid_t pid = -1;
  std::string out_path, err_path;
};

/// Starts `binary` with `args`; its stdout and stderr go to the two files (created or truncated).
inline Child spawn(const std::string& binary, const std::vector<std::string>& args, const std::string& out_path,
                   const std::string& err_path) {
  Child c{-1, out_path, err_path};
  c.pid = ::fork();
  if (c.pid == 0) {
    const int out = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(out, 1);
    ::dup2(err, 2);
    std::vector<char*> argv{const_cast<char*>(binary.c_str())};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(binary.c_str(), argv.data());
    ::_exit(126);
  }
  return c;
}

/// Its exit code (128 + the signal when a signal ended it), or -1 when it had not exited within the
/// timeout: then it is killed, so no test leaves a process behind.
inline int wait_exit(pid_t pid, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int status = 0;
  while (std::chrono::steady_clock::now() < end) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return -1;
}

/// Polls `ok` every 5 ms; false when it has not held within the timeout.
inline bool wait_until(const std::function<bool()>& ok, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!ok()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

struct Finished {
  int code = -1;
  std::string out, err;
};

inline Finished finish(const Child& c, double timeout_s) {
  Finished f;
  f.code = wait_exit(c.pid, timeout_s);
  f.out = read_text(c.out_path);
  f.err = read_text(c.err_path);
  return f;
}

/// Runs `binary` to its end (or the timeout) with its output in `dir` (`name`.out, `name`.err);
/// `while_running`, if given, is called with the pid once it has started.
inline Finished run_to_end(const std::string& binary, const std::vector<std::string>& args, const TempDir& dir,
                           double timeout_s, const std::function<void(pid_t)>& while_running = nullptr,
                           const std::string& name = "cli") {
  const Child c = spawn(binary, args, dir.file(name + ".out"), dir.file(name + ".err"));
  if (while_running) while_running(c.pid);
  return finish(c, timeout_s);
}

}  // namespace pogo::test_support
