// Participant churn against a long-running participant (fault campaign: "14 tools exit together, the plant
// emulator aborts in Fast DDS PDP.cpp:1140 check_remote_participant_liveliness"). See README.md here.
//
//   churn run [options]   the driver: starts one survivor, then per round N leavers that join, match, live a while
//                          and leave at the same moment (a pipe closed under all of them); fails when the survivor dies
//   churn survivor        a service-like participant: 60 Hz stream writer, status writer, two readers
//   churn leaver          a tool-like participant that matches the survivor, waits for the barrier, then leaves
//
// Every participant comes from the project's profile (pogo_participant, loopback only) through pogo::dds::Participant.
// --lease-ms makes the driver write a copy of that profile, with only the discovery lease changed, under /tmp and point
// POGO_DDS_PROFILES at it: the abort needs a lease check of a leaver to fall inside its removal, and a short lease
// makes those checks frequent enough to measure within seconds (see README.md).

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "pogo/dds/endpoints.hpp"
#include "pogo/dds/participant.hpp"
#include "pogo/dds/shm_segments.hpp"
#include "pogo/dds/topics.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;
namespace msg = pogo::msg;
namespace dds = pogo::dds;

std::string self_exe;

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count();
}

/// The value after `--name`, or `fallback`.
std::string arg(int argc, char** argv, const std::string& name, const std::string& fallback) {
  for (int i = 0; i + 1 < argc; ++i)
    if (name == argv[i]) return argv[i + 1];
  return fallback;
}
bool flag(int argc, char** argv, const std::string& name) {
  for (int i = 0; i < argc; ++i)
    if (name == argv[i]) return true;
  return false;
}

/// True when `fd` is readable or hung up within `timeout_ms` (a closed pipe: the barrier fell, or the driver left).
bool wait_fd(int fd, int timeout_ms) {
  pollfd p{fd, POLLIN, 0};
  return ::poll(&p, 1, timeout_ms) > 0;
}

// ---------------------------------------------------------------------------------------------------- survivor
// Runs until its stdin closes (the driver's end), like a service: publishes poses at 60 Hz and a status at 10 Hz,
// takes commands and emulator controls. Exits 0; an abort inside Fast DDS shows as SIGABRT to the driver.
int survivor() {
  dds::Participant p(dds::DdsConfig{});
  dds::Writer<msg::MocapPosePubSubType> poses(p, dds::kPoseTopic);
  dds::Writer<msg::ServiceStatusPubSubType> status(p, dds::kStatusTopic);
  dds::Reader<msg::ControlCommandPubSubType> commands(p, dds::kCommandTopic);
  dds::Reader<msg::EmulatorControlPubSubType> controls(p, dds::kEmulatorControlTopic);
  std::printf("ready\n");
  std::fflush(stdout);
  msg::MocapPose pose;
  pose.vehicle_id(1);
  msg::ServiceStatus st;
  st.instance("churn-survivor");
  st.service("churn-survivor");
  st.started_ns(now_ns());
  std::uint64_t tick = 0, samples_in = 0;
  auto next = Clock::now();
  for (;;) {
    next += 16667us;
    const auto wait_ms = std::chrono::duration_cast<std::chrono::milliseconds>(next - Clock::now()).count();
    if (wait_fd(STDIN_FILENO, wait_ms > 0 ? static_cast<int>(wait_ms) : 0)) break;  // driver closed our stdin
    pose.mean_error_m(static_cast<double>(tick));
    poses.write(pose);
    if (tick % 6 == 0) {
      st.stamp_ns(now_ns());
      st.heartbeat(tick / 6);
      st.samples_in(samples_in);
      status.write(st);
    }
    samples_in += commands.take_all().size() + controls.take_all().size();
    ++tick;
  }
  std::fprintf(stderr, "churn survivor: clean exit after %llu ticks, %llu samples in\n",
               static_cast<unsigned long long>(tick), static_cast<unsigned long long>(samples_in));
  return 0;
}

// ---------------------------------------------------------------------------------------------------- leaver
enum class Exit { normal, kill, exit, quick, vanish };

Exit parse_exit(const std::string& s) {
  if (s == "normal") return Exit::normal;  // destructors: endpoints and participant deleted (DATA(p[UD]) sent)
  if (s == "kill") return Exit::kill;      // SIGKILL: nothing sent, the survivor drops it at lease expiry
  if (s == "exit") return Exit::exit;      // std::exit with the participant never deleted (the factory's destructor does)
  if (s == "quick") return Exit::quick;    // _exit with everything alive: like kill
  if (s == "vanish") return Exit::vanish;  // the avoidance: endpoints deleted, participant never deleted, _exit
  throw std::invalid_argument("unknown exit mode " + s);
}

struct LeaverEndpoints {
  explicit LeaverEndpoints(dds::Participant& p)
      : poses(p, dds::kPoseTopic),
        status(p, dds::kStatusTopic),
        commands(p, dds::kCommandTopic),
        controls(p, dds::kEmulatorControlTopic) {}
  bool matched() const { return poses.matched() > 0 && status.matched() > 0 && commands.matched() > 0 && controls.matched() > 0; }
  dds::Reader<msg::MocapPosePubSubType> poses;
  dds::Reader<msg::ServiceStatusPubSubType> status;
  dds::Writer<msg::ControlCommandPubSubType> commands;
  dds::Writer<msg::EmulatorControlPubSubType> controls;
};

/// Joins, matches the survivor (then writes one byte to --ready-fd), publishes commands at 60 Hz until --go-fd
/// closes, then leaves the way --exit says.
int leaver(int argc, char** argv) {
  const Exit how = parse_exit(arg(argc, argv, "--exit", "normal"));
  const int go_fd = std::stoi(arg(argc, argv, "--go-fd", "-1"));
  const int ready_fd = std::stoi(arg(argc, argv, "--ready-fd", "-1"));
  const int index = std::stoi(arg(argc, argv, "--index", "0"));
  // The participant is heap-held so the exit modes can leave it undeleted.
  dds::DdsConfig config;
  config.participant_profile = arg(argc, argv, "--profile", dds::kServiceProfile);
  auto* participant = new dds::Participant(config);
  auto endpoints = std::make_unique<LeaverEndpoints>(*participant);
  msg::ControlCommand cmd;
  cmd.vehicle_id(static_cast<std::uint16_t>(index + 1));
  bool told = false;
  std::uint64_t n = 0;
  for (;;) {
    if (wait_fd(go_fd, 16)) break;  // the barrier: the driver closed the pipe under every leaver at once
    cmd.goal_stamp_ns(static_cast<std::int64_t>(n++));
    endpoints->commands.write(cmd);
    endpoints->poses.take_all();
    endpoints->status.take_all();
    if (!told && endpoints->matched()) {
      const char b = 'm';
      if (::write(ready_fd, &b, 1) != 1) return 3;
      told = true;
    }
  }
  switch (how) {
    case Exit::normal:
      endpoints.reset();
      delete participant;
      return 0;
    case Exit::kill:
      ::raise(SIGKILL);
      return 4;
    case Exit::exit:
      std::exit(0);
    case Exit::quick:
      ::_exit(0);
    case Exit::vanish:
      // What README.md proposes for pogo::dds::Participant (exit_process): endpoints deleted (their DATA(r/w[UD])
      // unmatch them in the survivor at once), participant never deleted and no static destructors (std::_Exit), so
      // no DATA(p[UD]): the survivor removes this participant only at lease expiry, on its event thread alone.
      endpoints.reset();
      participant->get()->delete_contained_entities();
      std::this_thread::sleep_for(50ms);  // let the reliable EDP writers get the disposals acknowledged
      std::fflush(nullptr);
      std::_Exit(0);
  }
  return 0;
}

// ---------------------------------------------------------------------------------------------------- driver
struct Child {
  pid_t pid = -1;
  int fd = -1;  // our end of its stdin (survivor) or -1
};

pid_t spawn(const std::vector<std::string>& args, int stdin_fd, int stdout_fd, int stderr_fd, const std::vector<int>& keep) {
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  if (stdin_fd >= 0) ::dup2(stdin_fd, STDIN_FILENO);
  if (stdout_fd >= 0) ::dup2(stdout_fd, STDOUT_FILENO);
  if (stderr_fd >= 0) ::dup2(stderr_fd, STDERR_FILENO);
  for (int fd = 3; fd < 1024; ++fd) {
    bool k = false;
    for (int x : keep) k = k || x == fd;
    if (!k) ::close(fd);
  }
  std::vector<char*> av;
  for (const auto& a : args) av.push_back(const_cast<char*>(a.c_str()));
  av.push_back(nullptr);
  ::execv(self_exe.c_str(), av.data());
  ::_exit(127);
}

/// waitpid with a deadline; SIGKILLs the child when it is not gone by then. Returns the wait status.
int reap(pid_t pid, std::chrono::milliseconds timeout, bool* timed_out = nullptr) {
  const auto end = Clock::now() + timeout;
  int status = 0;
  for (;;) {
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) return status;
    if (Clock::now() > end) {
      if (timed_out) *timed_out = true;
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      return status;
    }
    std::this_thread::sleep_for(5ms);
  }
}

std::string describe(int status) {
  if (WIFEXITED(status)) return "exit " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("signal ") + strsignal(WTERMSIG(status));
  return "status " + std::to_string(status);
}

/// A copy of the profiles file with the participant's discovery lease set (announcements at a third of it).
std::string profile_with_lease(const std::string& dir, int lease_ms) {
  std::ifstream in(dds::default_profiles_file());
  std::stringstream ss;
  ss << in.rdbuf();
  std::string xml = ss.str();
  auto dur = [](int ms) {
    return "<sec>" + std::to_string(ms / 1000) + "</sec><nanosec>" + std::to_string((ms % 1000) * 1000000) + "</nanosec>";
  };
  const std::string tag = "<discovery_config>";
  const auto at = xml.find(tag);
  if (at == std::string::npos) throw std::runtime_error("no <discovery_config> in " + dds::default_profiles_file());
  xml.insert(at + tag.size(), "<leaseDuration>" + dur(lease_ms) + "</leaseDuration><leaseAnnouncement>" +
                                  dur(std::max(1, lease_ms / 3)) + "</leaseAnnouncement>");
  const std::string path = dir + "/profiles.xml";
  std::ofstream(path) << xml;
  return path;
}

struct Survivor {
  pid_t pid = -1;
  int stdin_w = -1;
  std::string log;
};

/// --widen-us: the survivor (only) runs with widen_shim.cpp preloaded, delaying each of its lease checks.
long widen_us = 0;

Survivor start_survivor(const std::string& log) {
  int in[2], out[2];
  if (::pipe(in) != 0 || ::pipe(out) != 0) throw std::runtime_error("pipe");
  const int err = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  Survivor s;
  s.log = log;
  if (widen_us > 0) {
    ::setenv("LD_PRELOAD", POGO_CHURN_WIDEN_SHIM, 1);
    ::setenv("POGO_CHURN_WIDEN_US", std::to_string(widen_us).c_str(), 1);
  }
  s.pid = spawn({self_exe, "survivor"}, in[0], out[1], err, {});
  ::unsetenv("LD_PRELOAD");
  ::unsetenv("POGO_CHURN_WIDEN_US");
  ::close(in[0]);
  ::close(out[1]);
  ::close(err);
  s.stdin_w = in[1];
  ::fcntl(s.stdin_w, F_SETFD, FD_CLOEXEC);
  char buf[16] = {};
  if (!wait_fd(out[0], 10000) || ::read(out[0], buf, sizeof buf) <= 0) throw std::runtime_error("survivor did not start");
  ::close(out[0]);
  return s;
}

std::string tail_of(const std::string& path) {
  std::ifstream in(path);
  std::string line, out;
  while (std::getline(in, line)) out += "    | " + line + "\n";
  return out;
}

int run(int argc, char** argv) {
  const int rounds = std::stoi(arg(argc, argv, "--rounds", "8"));
  const int leavers = std::stoi(arg(argc, argv, "--leavers", "14"));
  const std::string exit_mode = arg(argc, argv, "--exit", "normal");  // a mode, or "mix" (normal, kill, exit in turn)
  const int lease_ms = std::stoi(arg(argc, argv, "--lease-ms", "0"));  // 0: the profile's own (Fast DDS default 20 s)
  const int life_ms = std::stoi(arg(argc, argv, "--life-ms", "1500"));  // matched time before the barrier falls
  const int settle_ms = std::stoi(arg(argc, argv, "--settle-ms", std::to_string(lease_ms > 0 ? 2 * lease_ms + 300 : 500)));
  const int budget_s = std::stoi(arg(argc, argv, "--budget-s", "0"));  // stop starting rounds after this (0: none)
  const bool keep_going = flag(argc, argv, "--keep-going");  // restart the survivor after an abort and count
  const std::string domain = arg(argc, argv, "--domain", "201");
  widen_us = std::stol(arg(argc, argv, "--widen-us", "0"));
  // The leavers' participant profile: pogo_tool is what the project's tools use (a lease longer than they live).
  const std::string leaver_profile = arg(argc, argv, "--leaver-profile", dds::kServiceProfile);

  char tmpl[] = "/tmp/pogo-churn-XXXXXX";
  const std::string dir = ::mkdtemp(tmpl);
  ::setenv("POGO_DOMAIN", domain.c_str(), 1);
  if (lease_ms > 0) ::setenv("POGO_DDS_PROFILES", profile_with_lease(dir, lease_ms).c_str(), 1);
  std::printf("churn: domain %s, profiles %s, %d rounds x %d leavers (exit %s, profile %s), lease %s, life %d ms, settle %d ms, "
              "lease checks widened by %ld us\n",
              domain.c_str(), dds::default_profiles_file().c_str(), rounds, leavers, exit_mode.c_str(), leaver_profile.c_str(),
              lease_ms > 0 ? (std::to_string(lease_ms) + " ms").c_str() : "profile default", life_ms, settle_ms, widen_us);
  std::fflush(stdout);

  const auto t0 = Clock::now();
  int unmatched_rounds = 0, zombies = 0;
  int survivor_no = 0;
  Survivor s = start_survivor(dir + "/survivor" + std::to_string(survivor_no) + ".log");
  int aborts = 0, done = 0, assert_hits = 0, stuck = 0;
  const char* modes[] = {"normal", "kill", "exit"};
  for (int r = 0; r < rounds; ++r) {
    if (budget_s > 0 && Clock::now() - t0 > std::chrono::seconds(budget_s)) break;
    int go[2], ready[2];
    if (::pipe(go) != 0 || ::pipe(ready) != 0) throw std::runtime_error("pipe");
    std::vector<pid_t> kids;
    for (int i = 0; i < leavers; ++i) {
      const std::string m = exit_mode == "mix" ? modes[i % 3] : exit_mode;
      kids.push_back(spawn({self_exe, "leaver", "--exit", m, "--go-fd", std::to_string(go[0]), "--ready-fd",
                            std::to_string(ready[1]), "--index", std::to_string(i), "--profile", leaver_profile},
                           -1, -1, -1, {go[0], ready[1]}));
    }
    ::close(go[0]);
    ::close(ready[1]);
    int matched = 0;
    const auto match_end = Clock::now() + 15s;
    while (matched < leavers && Clock::now() < match_end) {
      if (!wait_fd(ready[0], 100)) continue;
      char buf[64];
      const auto n = ::read(ready[0], buf, sizeof buf);
      if (n <= 0) break;
      matched += static_cast<int>(n);
    }
    ::close(ready[0]);
    std::this_thread::sleep_for(std::chrono::milliseconds(life_ms));
    ::close(go[1]);  // the barrier: every leaver leaves now
    bool timed_out = false;
    for (pid_t k : kids) reap(k, 10s, &timed_out);
    if (timed_out) ++stuck;
    // The survivor drops the leavers now (disposals) or at their lease expiry (kill, quick, vanish).
    int status = 0;
    pid_t gone = 0;
    const auto settle_end = Clock::now() + std::chrono::milliseconds(settle_ms);
    while (Clock::now() < settle_end && (gone = ::waitpid(s.pid, &status, WNOHANG)) == 0) std::this_thread::sleep_for(10ms);
    ++done;
    if (matched < leavers) ++unmatched_rounds;
    zombies += dds::remove_zombie_shm_segments().removed;
    std::printf("round %2d: %2d/%d leavers matched, left; survivor %s\n", r + 1, matched, leavers,
                gone == s.pid ? describe(status).c_str() : "alive");
    std::fflush(stdout);
    if (gone == s.pid) {
      ++aborts;
      const std::string log = tail_of(s.log);
      if (log.find("check_remote_participant_liveliness") != std::string::npos) ++assert_hits;
      std::printf("  survivor died (%s); its stderr:\n%s", describe(status).c_str(), log.c_str());
      std::fflush(stdout);
      if (!keep_going) break;
      ::close(s.stdin_w);
      s = start_survivor(dir + "/survivor" + std::to_string(++survivor_no) + ".log");
    }
  }
  // A clean end: close the survivor's stdin, it must exit 0.
  bool survivor_ok = true;
  if (::waitpid(s.pid, nullptr, WNOHANG) == 0) {
    ::close(s.stdin_w);
    const int status = reap(s.pid, 10s);
    if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0)) {
      survivor_ok = false;
      std::printf("survivor's final exit: %s\n%s", describe(status).c_str(), tail_of(s.log).c_str());
    }
  }
  std::this_thread::sleep_for(2s);  // the last round's segments must be 2 s old to count as zombies
  zombies += dds::remove_zombie_shm_segments().removed;
  const double secs = std::chrono::duration<double>(Clock::now() - t0).count();
  std::printf("RESULT exit=%s leavers=%d lease_ms=%d widen_us=%ld rounds=%d survivor_aborts=%d (PDP.cpp assert: %d) "
              "stuck_leaver_rounds=%d unmatched_rounds=%d zombie_shm_segments_removed=%d in %.1f s\n",
              exit_mode.c_str(), leavers, lease_ms, widen_us, done, aborts, assert_hits, stuck, unmatched_rounds, zombies, secs);
  std::filesystem::remove_all(dir);
  // A run whose leavers mostly never matched did not exercise anything: that is a failure too.
  if (done == 0 || 2 * unmatched_rounds > done) {
    std::printf("FAIL: the leavers did not match the survivor in %d of %d rounds\n", unmatched_rounds, done);
    return 1;
  }
  return (aborts == 0 && survivor_ok) ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  self_exe = std::filesystem::read_symlink("/proc/self/exe").string();
  const std::string mode = argc > 1 ? argv[1] : "";
  try {
    if (mode == "survivor") return survivor();
    if (mode == "leaver") return leaver(argc, argv);
    if (mode == "run") return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "churn %s: %s\n", mode.c_str(), e.what());
    return 2;
  }
  std::fprintf(stderr, "usage: churn run|survivor|leaver [options] (see README.md)\n");
  return 2;
}
