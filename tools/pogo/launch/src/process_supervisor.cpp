// The `pogo launch` supervisor: one thread, one poll loop over the children's pipes, a self-pipe for
// signals and timers for delayed starts, restarts, --duration and the stop escalation.
#include "pogo/launch/process_supervisor.hpp"

#include "pogo/launch/restart_policy.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "pogo/dds/shm_segments.hpp"

extern char** environ;

namespace pogo::launch {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::size_t kMaxLine = 16 * 1024;

[[noreturn]] void throw_errno(const char* what) { throw std::system_error(errno, std::generic_category(), what); }

std::string seconds(double s) {
  std::ostringstream o;
  o << s;
  return o.str() + " s";
}

Clock::duration to_duration(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

std::string signal_name(int sig) {
  const char* abbrev = sigabbrev_np(sig);
  return abbrev ? std::string("SIG") + abbrev : "signal " + std::to_string(sig);
}

// Writes all of `s`, retrying on EINTR and waiting while a non-blocking fd is full. Output that
// cannot be written (a closed pipe, say) is dropped: a supervisor must not die of its log.
void write_all(int fd, std::string_view s) {
  while (!s.empty()) {
    const ssize_t n = ::write(fd, s.data(), s.size());
    if (n > 0) {
      s.remove_prefix(static_cast<std::size_t>(n));
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      pollfd p{fd, POLLOUT, 0};
      if (::poll(&p, 1, 1000) <= 0) return;
    } else {
      return;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Signals arrive through a self-pipe, so the poll loop sees them as readable bytes.

int g_signal_write_fd = -1;

extern "C" void on_signal(int sig) {
  const int saved = errno;
  const unsigned char b = static_cast<unsigned char>(sig);
  if (g_signal_write_fd >= 0) {
    [[maybe_unused]] const ssize_t n = ::write(g_signal_write_fd, &b, 1);
  }
  errno = saved;
}

class SignalScope {
 public:
  SignalScope() {
    if (::pipe2(fds_.data(), O_CLOEXEC | O_NONBLOCK) != 0) throw_errno("pipe2");
    g_signal_write_fd = fds_[1];
    for (std::size_t i = 0; i < kCaught.size(); ++i) {
      struct sigaction sa {};
      sa.sa_handler = on_signal;
      sigemptyset(&sa.sa_mask);
      sa.sa_flags = SA_RESTART | (kCaught[i] == SIGCHLD ? SA_NOCLDSTOP : 0);
      ::sigaction(kCaught[i], &sa, &old_[i]);
    }
    struct sigaction ign {};
    ign.sa_handler = SIG_IGN;
    sigemptyset(&ign.sa_mask);
    ::sigaction(SIGPIPE, &ign, &old_pipe_);
    sigset_t unblock;
    sigemptyset(&unblock);
    for (int s : kCaught) sigaddset(&unblock, s);
    ::sigprocmask(SIG_UNBLOCK, &unblock, &old_mask_);
  }
  ~SignalScope() {
    ::sigprocmask(SIG_SETMASK, &old_mask_, nullptr);
    for (std::size_t i = 0; i < kCaught.size(); ++i) ::sigaction(kCaught[i], &old_[i], nullptr);
    ::sigaction(SIGPIPE, &old_pipe_, nullptr);
    g_signal_write_fd = -1;
    ::close(fds_[0]);
    ::close(fds_[1]);
  }
  SignalScope(const SignalScope&) = delete;
  SignalScope& operator=(const SignalScope&) = delete;

  int read_fd() const { return fds_[0]; }

  /// The signals received since the last call, in order.
  std::vector<int> take() {
    std::vector<int> out;
    std::array<unsigned char, 64> buf{};
    while (true) {
      const ssize_t n = ::read(fds_[0], buf.data(), buf.size());
      if (n <= 0) break;
      out.insert(out.end(), buf.begin(), buf.begin() + n);
    }
    return out;
  }

 private:
  static constexpr std::array<int, 4> kCaught{SIGINT, SIGTERM, SIGHUP, SIGCHLD};
  std::array<int, 2> fds_{-1, -1};
  std::array<struct sigaction, 4> old_{};
  struct sigaction old_pipe_ {};
  sigset_t old_mask_{};
};

// ---------------------------------------------------------------------------------------------
// The sentinel: kills every registered process group when the launcher goes away without saying
// goodbye (the pipe reaches end-of-file while groups are still registered).

class Sentinel {
 public:
  Sentinel() {
    std::array<int, 2> fds{};
    if (::pipe2(fds.data(), O_CLOEXEC) != 0) throw_errno("pipe2");
    pid_ = ::fork();
    if (pid_ < 0) throw_errno("fork");
    if (pid_ == 0) {
      ::close(fds[1]);
      serve(fds[0]);
    }
    ::close(fds[0]);
    write_fd_ = fds[1];
  }
  ~Sentinel() {
    ::close(write_fd_);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
  }
  Sentinel(const Sentinel&) = delete;
  Sentinel& operator=(const Sentinel&) = delete;

  pid_t pid() const { return pid_; }
  void watch(pid_t group) { send('W', group); }
  void forget(pid_t group) { send('F', group); }

 private:
  void send(char op, pid_t group) {
    std::array<char, 1 + sizeof(pid_t)> msg{};
    msg[0] = op;
    std::memcpy(msg.data() + 1, &group, sizeof(pid_t));
    write_all(write_fd_, std::string_view(msg.data(), msg.size()));  // < PIPE_BUF: one atomic write
  }

  [[noreturn]] static void serve(int read_fd) {
    ::setpgid(0, 0);  // signals to the launcher's process group do not reach it
    ::prctl(PR_SET_NAME, "pogo-sentinel", 0, 0, 0);
    for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGTSTP, SIGTTIN, SIGTTOU}) ::signal(s, SIG_IGN);
    ::signal(SIGCHLD, SIG_DFL);
    const int rd = ::fcntl(read_fd, F_DUPFD_CLOEXEC, 3);  // out of the way of 0-2, whatever they were
    const int null = ::open("/dev/null", O_RDWR);
    for (int fd = 0; fd <= 2; ++fd) ::dup2(null, fd);
    if (rd != 3) ::dup2(rd, 3);
    if (::close_range(4, ~0U, 0) != 0) {
      for (int fd = 4; fd < 65536; ++fd) ::close(fd);
    }
    std::vector<pid_t> groups;
    std::array<char, 1 + sizeof(pid_t)> msg{};
    std::size_t have = 0;
    while (true) {
      const ssize_t n = ::read(3, msg.data() + have, msg.size() - have);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      have += static_cast<std::size_t>(n);
      if (have < msg.size()) continue;
      have = 0;
      pid_t g = 0;
      std::memcpy(&g, msg.data() + 1, sizeof(pid_t));
      if (msg[0] == 'W') {
        groups.push_back(g);
      } else {
        groups.erase(std::remove(groups.begin(), groups.end(), g), groups.end());
      }
    }
    for (pid_t g : groups) ::kill(-g, SIGKILL);
    ::_exit(0);
  }

  pid_t pid_ = -1;
  int write_fd_ = -1;
};

// ---------------------------------------------------------------------------------------------

struct Stream {
  int fd = -1;
  std::string buffer;
  bool is_err = false;
};

enum class State { kWaiting, kScheduled, kRunning, kDone };

// A process seen stopped (SIGSTOP, a tracer) this long is killed, so that its restart policy applies.
constexpr double kStoppedLimitS = 3.0;

struct Proc {
  const ProcessSpec* spec = nullptr;
  std::optional<std::regex> ready_re;
  int dep = -1;  ///< index of the process it starts after, -1: none
  std::string prefix_out, prefix_err;
  State state = State::kScheduled;
  Clock::time_point start_at{};
  Clock::time_point started_at{};
  pid_t pid = -1;  ///< also its process group
  Stream out, err;
  std::optional<RestartPolicy> policy;  ///< what its ends lead to (restart_policy.hpp)
  std::optional<Clock::time_point> stopped_since;  ///< seen stopped (SIGSTOP, ^Z) since then
  bool ready = false;  ///< ready at least once: what start_after waits for
  bool ready_this_run = false;
};

const char* const kPalette[] = {"\033[32m", "\033[33m", "\033[34m", "\033[35m", "\033[36m",
                                "\033[92m", "\033[93m", "\033[94m", "\033[95m", "\033[96m"};

std::string make_prefix(const std::string& name, std::size_t width, const char* color) {
  const std::string tag = "[" + name + "]";
  const std::string pad(width + 2 - tag.size() + 1, ' ');
  return color ? std::string(color) + tag + "\033[0m" + pad : tag + pad;
}

class ProcessSupervisor {
 public:
  ProcessSupervisor(const Graph& g, const RunOptions& o) : graph_(g), opts_(o) {
    grace_ = opts_.grace_period_s.value_or(graph_.grace_period_s);
    std::size_t width = 6;  // "launch"
    for (const auto& p : graph_.processes) width = std::max(width, p.name.size());
    launch_prefix_ = make_prefix("launch", width, opts_.color_err ? "\033[1m" : nullptr);
    procs_.resize(graph_.processes.size());
    for (std::size_t i = 0; i < procs_.size(); ++i) {
      Proc& p = procs_[i];
      p.spec = &graph_.processes[i];
      p.policy.emplace(*p.spec);
      const char* color = kPalette[i % std::size(kPalette)];
      p.prefix_out = make_prefix(p.spec->name, width, opts_.color_out ? color : nullptr);
      p.prefix_err = make_prefix(p.spec->name, width, opts_.color_err ? color : nullptr);
      p.err.is_err = true;
      if (p.spec->ready_line) p.ready_re.emplace(*p.spec->ready_line);
    }
  }

  ~ProcessSupervisor() {
    // Only reached with children still running when something threw: leave nothing behind.
    for (auto& p : procs_) {
      if (p.state != State::kRunning) continue;
      ::kill(-p.pid, SIGKILL);
      int status = 0;
      while (::waitpid(p.pid, &status, 0) < 0 && errno == EINTR) {
      }
      sentinel_.forget(p.pid);
      close_stream(p.out);
      close_stream(p.err);
    }
  }
  ProcessSupervisor(const ProcessSupervisor&) = delete;
  ProcessSupervisor& operator=(const ProcessSupervisor&) = delete;

  RunResult run() {
    const Clock::time_point t0 = Clock::now();
    begin(t0);
    while (true) {
      Clock::time_point now = Clock::now();
      if (!stopping_ && opts_.duration_s > 0.0 && now >= t0 + to_duration(opts_.duration_s)) {
        begin_stop("--duration " + seconds(opts_.duration_s) + " reached", 0, "");
      }
      schedule(now);
      if (stopping_) escalate(now);
      prune_lingering(now);
      kill_stopped(now);
      if (finished()) break;
      poll_once(timeout_ms(now, t0));
      for (int sig : signals_.take()) {
        if (sig != SIGCHLD) on_launcher_signal(sig);
      }
      reap();
    }
    log("graph '" + graph_.name + "' done, exit code " + std::to_string(result_.exit_code));
    return result_;
  }

 private:
  void log(const std::string& msg) { write_all(opts_.err_fd, launch_prefix_ + msg + "\n"); }

  // A child that is stopped (SIGSTOP, ^Z) holds its vehicle's data flow while looking alive to waitpid.
  // After kStoppedLimitS it is killed, so that its restart policy (or a required process's failure) applies.
  void kill_stopped(Clock::time_point now) {
    if (stopping_) return;
    for (auto& p : procs_) {
      if (p.state != State::kRunning || p.pid <= 0) continue;
      if (!is_stopped(p.pid)) {
        p.stopped_since.reset();
        continue;
      }
      if (!p.stopped_since) p.stopped_since = now;
      if (now - *p.stopped_since < to_duration(kStoppedLimitS)) continue;
      log(p.spec->name + " has been stopped (SIGSTOP?) for " + seconds(kStoppedLimitS) + ": killing it");
      ::kill(-p.pid, SIGKILL);
      p.stopped_since.reset();
    }
  }

  static bool is_stopped(pid_t pid) {
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
    const auto close = text.rfind(')');  // the name in parentheses may itself hold spaces and parentheses
    if (close == std::string::npos || close + 2 >= text.size()) return false;
    // 'T' only: a job-control stop (SIGSTOP, ^Z). 't' is a tracer's stop, which a process under strace (the loopback
    // guard traces every process of a graph test) is in at each of its syscalls: on a loaded host a 1 kHz emulator was
    // seen in it at every look for 3 s and killed. A traced process that is stopped is its tracer's to resume.
    return text[close + 2] == 'T';
  }

  int index_of(const std::string& name) const {
    for (std::size_t i = 0; i < procs_.size(); ++i) {
      if (procs_[i].spec->name == name) return static_cast<int>(i);
    }
    return -1;
  }

  void begin(Clock::time_point t0) {
    std::string msg = "graph '" + graph_.name + "' (" + graph_.file + "): " + std::to_string(procs_.size()) +
                      (procs_.size() == 1 ? " process" : " processes");
    if (!graph_.id.empty()) msg += "; graph id " + graph_.id;
    if (!graph_.not_started.empty()) {
      msg += "; not started:";
      for (const auto& n : graph_.not_started) msg += " " + n;
    }
    log(msg);
    clean_shm("before the start");
    for (auto& p : procs_) {
      p.state = State::kScheduled;
      p.start_at = t0;
      if (!p.spec->start_after) continue;
      p.dep = index_of(p.spec->start_after->process);
      if (p.dep >= 0) {
        p.state = State::kWaiting;
      } else {
        log(p.spec->name + ": '" + p.spec->start_after->process + "' is not started, nothing to wait for");
        p.start_at = t0 + to_duration(p.spec->start_after->delay_s);
      }
    }
  }

  // Starts what is due and moves waiting processes on once what they wait for is ready.
  void schedule(Clock::time_point now) {
    if (stopping_) return;
    for (bool changed = true; changed && !stopping_;) {
      changed = false;
      for (auto& p : procs_) {
        if (p.state == State::kWaiting) {
          const Proc& d = procs_[static_cast<std::size_t>(p.dep)];
          if (d.ready) {
            p.state = State::kScheduled;
            p.start_at = now + to_duration(p.spec->start_after->delay_s);
            changed = true;
          } else if (d.state == State::kDone) {
            p.state = State::kDone;
            changed = true;
            const std::string why = p.spec->name + " cannot start: '" + d.spec->name + "' ended before it was ready";
            if (p.spec->required) {
              begin_stop("required process " + why, 1, "required process " + why);
            } else {
              log(why);
            }
          }
        }
        if (p.state == State::kScheduled && p.start_at <= now && !stopping_) {
          spawn(p, now);
          changed = true;
        }
      }
    }
  }

  void spawn(Proc& p, Clock::time_point now) {
    const ProcessSpec& s = *p.spec;
    std::vector<std::string> env;
    for (char** e = environ; e && *e; ++e) env.emplace_back(*e);
    for (const auto& [k, v] : s.env) {
      const std::string head = k + "=";
      auto it = std::find_if(env.begin(), env.end(), [&](const std::string& e) { return e.rfind(head, 0) == 0; });
      if (it != env.end()) {
        *it = head + v;
      } else {
        env.push_back(head + v);
      }
    }
    std::vector<char*> argv, envp;
    for (const auto& a : s.command) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    for (auto& e : env) envp.push_back(e.data());
    envp.push_back(nullptr);
    const std::string exec_error = "pogo launch: cannot execute '" + s.command[0] + "': ";
    const std::string cwd = s.working_dir.string();
    const std::string cwd_error = "pogo launch: cannot enter '" + cwd + "': ";

    std::array<int, 2> out{}, err{};
    if (::pipe2(out.data(), O_CLOEXEC) != 0) throw_errno("pipe2");
    if (::pipe2(err.data(), O_CLOEXEC) != 0) {
      ::close(out[0]);
      ::close(out[1]);
      throw_errno("pipe2");
    }
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) {
      for (int fd : {out[0], out[1], err[0], err[1]}) ::close(fd);
      throw_errno("fork");
    }
    if (pid == 0) {
      ::setpgid(0, 0);
      ::prctl(PR_SET_PDEATHSIG, SIGKILL, 0, 0, 0);
      if (::getppid() != parent) ::_exit(127);  // the launcher died before the line above
      for (int sig = 1; sig < NSIG; ++sig) {
        if (sig != SIGKILL && sig != SIGSTOP) ::signal(sig, SIG_DFL);
      }
      sigset_t none;
      sigemptyset(&none);
      ::sigprocmask(SIG_SETMASK, &none, nullptr);
      // Move the pipe ends above 2 first, in case the launcher was started with 0-2 closed.
      const int o = ::fcntl(out[1], F_DUPFD_CLOEXEC, 3);
      const int e = ::fcntl(err[1], F_DUPFD_CLOEXEC, 3);
      const int null = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
      if (null >= 0) ::dup2(null, 0);
      ::dup2(o, 1);
      ::dup2(e, 2);
      if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) {
        write_all(2, cwd_error + std::strerror(errno) + "\n");
        ::_exit(127);
      }
      ::execve(argv[0], argv.data(), envp.data());
      const int error = errno;
      write_all(2, exec_error + std::strerror(error) + "\n");
      ::_exit(127);
    }
    ::setpgid(pid, pid);  // also here, so the group exists before anyone signals it
    sentinel_.watch(pid);
    ::close(out[1]);
    ::close(err[1]);
    for (int fd : {out[0], err[0]}) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
    p.out.fd = out[0];
    p.err.fd = err[0];
    p.pid = pid;
    p.state = State::kRunning;
    p.started_at = now;
    p.ready_this_run = false;
    std::string msg = s.name + " started (pid " + std::to_string(pid);
    if (p.policy->restarts() > 0) msg += ", restart " + std::to_string(p.policy->restarts());
    log(msg + ")");
    if (!p.ready_re) p.ready = true;
  }

  void emit(Proc& p, const Stream& st, std::string_view line) {
    std::string text = (st.is_err ? p.prefix_err : p.prefix_out);
    text.append(line);
    text += '\n';
    write_all(st.is_err ? opts_.err_fd : opts_.out_fd, text);
    if (p.ready_re && !p.ready_this_run && std::regex_search(line.begin(), line.end(), *p.ready_re)) {
      p.ready_this_run = true;
      p.ready = true;
      const double after = std::chrono::duration<double>(Clock::now() - p.started_at).count();
      log(p.spec->name + " is ready (" + seconds(std::round(after * 1000.0) / 1000.0) + " after its start)");
    }
  }

  // Reads what is available (all of it when `drain`); returns after end-of-file closed the stream.
  void read_stream(Proc& p, Stream& st, bool drain) {
    std::array<char, 65536> buf{};
    while (st.fd >= 0) {
      const ssize_t n = ::read(st.fd, buf.data(), buf.size());
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) return;  // EAGAIN: nothing more for now
      if (n == 0) {
        if (!st.buffer.empty()) emit(p, st, st.buffer);
        st.buffer.clear();
        close_stream(st);
        return;
      }
      st.buffer.append(buf.data(), static_cast<std::size_t>(n));
      std::size_t begin = 0;
      while (true) {
        const std::size_t nl = st.buffer.find('\n', begin);
        if (nl == std::string::npos) break;
        emit(p, st, std::string_view(st.buffer).substr(begin, nl - begin));
        begin = nl + 1;
      }
      st.buffer.erase(0, begin);
      while (st.buffer.size() >= kMaxLine) {
        emit(p, st, std::string_view(st.buffer).substr(0, kMaxLine));
        st.buffer.erase(0, kMaxLine);
      }
      if (!drain) return;
    }
  }

  static void close_stream(Stream& st) {
    if (st.fd >= 0) ::close(st.fd);
    st.fd = -1;
  }

  void poll_once(int timeout) {
    std::vector<pollfd> fds{{signals_.read_fd(), POLLIN, 0}};
    std::vector<std::pair<Proc*, Stream*>> who{{nullptr, nullptr}};
    for (auto& p : procs_) {
      for (Stream* st : {&p.out, &p.err}) {
        if (st->fd < 0) continue;
        fds.push_back({st->fd, POLLIN, 0});
        who.emplace_back(&p, st);
      }
    }
    const int n = ::poll(fds.data(), fds.size(), timeout);
    if (n <= 0) return;  // timeout or EINTR: the loop looks at the clock and the signals again
    for (std::size_t i = 1; i < fds.size(); ++i) {
      if (fds[i].revents & (POLLIN | POLLHUP | POLLERR)) read_stream(*who[i].first, *who[i].second, false);
    }
  }

  void reap() {
    while (true) {
      // Look first (WNOWAIT): while the exited leader is a zombie its process group id cannot be
      // reused, so what it left in its group can be killed safely before it is reaped.
      siginfo_t info{};
      if (::waitid(P_ALL, 0, &info, WEXITED | WNOHANG | WNOWAIT) != 0) {
        if (errno == EINTR) continue;
        return;
      }
      const pid_t pid = info.si_pid;
      if (pid == 0) return;
      const bool ours = std::any_of(procs_.begin(), procs_.end(),
                                    [&](const Proc& p) { return p.state == State::kRunning && p.pid == pid; });
      if (ours) {
        ::kill(-pid, SIGKILL);
        lingering_.emplace_back(pid, Clock::now());
      }
      int status = 0;
      while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      if (pid == sentinel_.pid()) {
        log("warning: the sentinel process ended (" + describe_wait_status(status) + ")");
        continue;
      }
      for (auto& p : procs_) {
        if (p.state == State::kRunning && p.pid == pid) {
          on_exit(p, status);
          break;
        }
      }
      // Anything else is an orphaned grandchild handed to us as subreaper: reaped, nothing to do.
    }
  }

  void on_exit(Proc& p, int status) {
    const Clock::time_point now = Clock::now();
    sentinel_.forget(p.pid);
    read_stream(p, p.out, true);
    read_stream(p, p.err, true);
    close_stream(p.out);
    close_stream(p.err);
    p.pid = -1;
    const ProcessSpec& s = *p.spec;
    const std::string how = describe_wait_status(status);
    if (WIFSIGNALED(status)) clean_shm("after " + s.name + " was " + how);
    if (stopping_) {
      p.state = State::kDone;
      log(s.name + " stopped (" + how + ")");
      return;
    }
    const bool failed = !(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    const ExitDecision d = p.policy->on_exit(std::chrono::duration<double>(now - p.started_at).count(), failed, how);
    switch (d.action) {
      case ExitDecision::Action::kRestart:
        p.state = State::kScheduled;
        p.start_at = now + to_duration(d.delay_s);
        log(d.message);
        return;
      case ExitDecision::Action::kStopGraph:
        p.state = State::kDone;
        begin_stop(d.message, d.exit_code, d.error);
        return;
      case ExitDecision::Action::kDone:
        p.state = State::kDone;
        log(d.message);
        return;
    }
  }

  void begin_stop(const std::string& reason, int exit_code, const std::string& error) {
    if (stopping_) return;
    stopping_ = true;
    stop_at_ = Clock::now();
    result_.exit_code = exit_code;
    result_.error = error;
    for (auto& p : procs_) {
      if (p.state == State::kWaiting || p.state == State::kScheduled) p.state = State::kDone;
    }
    log("stopping the graph: " + reason);
    signal_running(SIGINT);
  }

  void signal_running(int sig) {
    std::string names;
    for (auto& p : procs_) {
      if (p.state != State::kRunning) continue;
      ::kill(-p.pid, sig);
      names += " " + p.spec->name;
    }
    if (!names.empty()) log(signal_name(sig) + " to" + names);
  }

  void escalate(Clock::time_point now) {
    if (!term_sent_ && now >= stop_at_ + to_duration(grace_ / 2.0)) {
      term_sent_ = true;
      signal_running(SIGTERM);
    }
    if (!kill_sent_ && now >= stop_at_ + to_duration(grace_)) {
      kill_sent_ = true;
      signal_running(SIGKILL);
    }
  }

  void on_launcher_signal(int sig) {
    if (!stopping_) {
      begin_stop(signal_name(sig) + " received", sig == SIGINT ? 130 : 0, "");
    } else if (!term_sent_) {
      log(signal_name(sig) + " received again");
      term_sent_ = true;
      signal_running(SIGTERM);
    } else if (!kill_sent_) {
      log(signal_name(sig) + " received again");
      kill_sent_ = true;
      signal_running(SIGKILL);
    }
  }

  // Groups whose leader has exited but whose other members (SIGKILLed by reap()) have not finished
  // dying yet. They are orphans handed to this subreaper, so their exits wake the poll loop.
  void prune_lingering(Clock::time_point now) {
    std::erase_if(lingering_, [&](const std::pair<pid_t, Clock::time_point>& g) {
      if (::kill(-g.first, 0) != 0 && errno == ESRCH) return true;
      if (now - g.second < std::chrono::seconds(2)) return false;
      log("warning: process group " + std::to_string(g.first) + " still has members 2 s after SIGKILL");
      return true;
    });
  }

  bool finished() {
    const auto done = [](const Proc& p) { return p.state == State::kDone; };
    if (!std::all_of(procs_.begin(), procs_.end(), done)) return false;
    prune_lingering(Clock::now());
    if (!lingering_.empty()) return false;
    if (!stopping_) log("every process has ended");
    clean_shm("at the end");
    return true;
  }

  void clean_shm(const std::string& when) {
    if (opts_.shm_dir.empty()) return;
    const dds::ShmCleanup c = dds::remove_zombie_shm_segments(opts_.shm_dir);
    if (c.removed == 0) return;
    log("removed " + std::to_string(c.removed) + " shared-memory segment" + (c.removed == 1 ? "" : "s") + " (" +
        std::to_string(c.bytes / 1024) + " KiB) that dead DDS participants left in " + opts_.shm_dir + " (" + when + ")");
  }

  int timeout_ms(Clock::time_point now, Clock::time_point t0) const {
    Clock::time_point next = now + std::chrono::seconds(1);
    for (const auto& p : procs_) {
      if (p.state == State::kScheduled) next = std::min(next, p.start_at);
    }
    if (!stopping_ && opts_.duration_s > 0.0) next = std::min(next, t0 + to_duration(opts_.duration_s));
    if (stopping_ && !term_sent_) next = std::min(next, stop_at_ + to_duration(grace_ / 2.0));
    if (stopping_ && !kill_sent_) next = std::min(next, stop_at_ + to_duration(grace_));
    if (!lingering_.empty()) next = std::min(next, now + std::chrono::milliseconds(10));
    const double ms = std::chrono::duration<double, std::milli>(next - now).count();
    return static_cast<int>(std::clamp(std::ceil(ms), 0.0, 1000.0));
  }

  // Orphaned grandchildren are handed to the launcher, so it can reap them and wait for them.
  struct SubreaperScope {
    int was = 0;
    SubreaperScope() {
      ::prctl(PR_GET_CHILD_SUBREAPER, &was, 0, 0, 0);
      ::prctl(PR_SET_CHILD_SUBREAPER, 1, 0, 0, 0);
    }
    ~SubreaperScope() { ::prctl(PR_SET_CHILD_SUBREAPER, was, 0, 0, 0); }
  };

  const Graph& graph_;
  const RunOptions& opts_;
  SubreaperScope subreaper_;
  double grace_ = 5.0;
  std::string launch_prefix_;
  SignalScope signals_;
  Sentinel sentinel_;
  std::vector<Proc> procs_;
  bool stopping_ = false;
  bool term_sent_ = false;
  bool kill_sent_ = false;
  Clock::time_point stop_at_{};
  std::vector<std::pair<pid_t, Clock::time_point>> lingering_;
  RunResult result_;
};

}  // namespace

std::string describe_wait_status(int status) {
  if (WIFEXITED(status)) return "exit code " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "killed by " + signal_name(WTERMSIG(status));
  return "wait status " + std::to_string(status);
}

RunResult run(const Graph& graph, const RunOptions& options) {
  if (graph.processes.empty()) throw std::invalid_argument("the graph has no process to start");
  // A launcher started with 0, 1 or 2 closed would otherwise hand those numbers to its own pipes,
  // and write the children's output into them.
  for (int fd = 0; fd <= 2; ++fd) {
    if (::fcntl(fd, F_GETFD) < 0 && errno == EBADF) ::open("/dev/null", fd == 0 ? O_RDONLY : O_WRONLY);
  }
  ProcessSupervisor s(graph, options);
  return s.run();
}

}  // namespace pogo::launch
