// The supervisor with /bin/sh scripts as children: output prefixing and line integrity, restarts,
// required processes, start_after and ready_line, env, --only/--skip, --duration, stopping on
// signals and no orphans, even when the launcher itself is SIGKILLed.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <regex>
#include <string>
#include <vector>

#include "launch_test_support.hpp"

namespace pogo::launch {
namespace {

using namespace test;

RunOptions for_seconds(double s) {
  RunOptions o;
  o.duration_s = s;
  return o;
}

TEST(ProcessSupervisor, PrefixesEveryLineAlignedAndNeverMixesPartialLines) {
  const std::string as(200, 'a');
  const std::string bs(300, 'b');
  const Graph g = graph_of(R"(
graph: chatty
processes:
  - name: a
    command: [/bin/sh, -c, 'i=0; while [ $i -lt 400 ]; do echo ")" + as + R"( $i"; i=$((i+1)); done']
  - name: bb
    command: [/bin/sh, -c, 'i=0; while [ $i -lt 400 ]; do echo ")" + bs + R"( $i"; echo "err $i" >&2; i=$((i+1)); done']
  - name: part
    command: [/bin/sh, -c, 'printf "first-"; sleep 0.1; printf "half\n"; printf "no-newline-at-end"']
)");
  const Captured c = run_captured(g);
  EXPECT_EQ(c.result.exit_code, 0) << c.err;

  // Every line is "[name]" padded to the width of "[launch]", a space, then one whole child line.
  std::vector<std::string> a_lines, b_lines, part_lines;
  const std::regex line_re(R"(^\[(a|bb|part)\] +(.*)$)");
  for (const auto& line : lines_of(c.out)) {
    std::smatch m;
    ASSERT_TRUE(std::regex_match(line, m, line_re)) << line.substr(0, 80);
    ASSERT_EQ(line.size() - m[2].length(), std::string("[launch] ").size()) << line.substr(0, 80);
    (m[1] == "a" ? a_lines : m[1] == "bb" ? b_lines : part_lines).push_back(m[2]);
  }
  ASSERT_EQ(a_lines.size(), 400u);
  ASSERT_EQ(b_lines.size(), 400u);
  for (std::size_t i = 0; i < 400; ++i) {
    EXPECT_EQ(a_lines[i], as + " " + std::to_string(i));
    EXPECT_EQ(b_lines[i], bs + " " + std::to_string(i));
  }
  EXPECT_EQ(part_lines, (std::vector<std::string>{"first-half", "no-newline-at-end"}));

  // stderr lines go to the launcher's stderr, with the same prefix; so do the launcher's own.
  EXPECT_EQ(count_of(c.err, "[bb]     err "), 400);
  EXPECT_NE(c.err.find("\n[bb]     err 399\n"), std::string::npos);
  EXPECT_NE(c.err.find("[launch] a started (pid "), std::string::npos);
  EXPECT_NE(c.err.find("[launch] every process has ended"), std::string::npos);
}

TEST(ProcessSupervisor, ColoursThePrefixesWhenAsked) {
  const Graph g = graph_of("graph: g\nprocesses: [{name: a, command: [/bin/sh, -c, 'echo hi']}]");
  RunOptions o;
  o.color_out = true;
  const Captured c = run_captured(g, o);
  EXPECT_EQ(c.out, "\033[32m[a]\033[0m      hi\n");
  EXPECT_EQ(c.err.find('\033'), std::string::npos);
}

TEST(ProcessSupervisor, RestartsOnFailureUpToMaxRestartsWithTheDelay) {
  const Graph g = graph_of(R"(
graph: g
processes:
  - name: flaky
    command: [/bin/sh, -c, 'echo run; exit 3']
    restart: on-failure
    max_restarts: 2
    restart_delay_s: 0.15
)");
  const Captured c = run_captured(g);
  EXPECT_EQ(c.result.exit_code, 0) << c.err;  // not required: its failure does not fail the graph
  EXPECT_EQ(count_of(c.out, "[flaky]  run\n"), 3);
  EXPECT_NE(c.err.find("flaky exited (exit code 3); restart 1 of 2 in 0.15 s"), std::string::npos) << c.err;
  EXPECT_NE(c.err.find("flaky exited (exit code 3); restart 2 of 2 in 0.15 s"), std::string::npos) << c.err;
  EXPECT_NE(c.err.find("flaky exited (exit code 3, after 2 restarts, no restarts left)"), std::string::npos) << c.err;
  EXPECT_GE(c.seconds, 0.3);
  EXPECT_LT(c.seconds, 2.0);
}

TEST(ProcessSupervisor, OnFailureStopsRestartingOnceTheProcessSucceeds) {
  TempDir d;
  const Graph g = graph_of(R"(
graph: g
processes:
  - name: w
    command: [/bin/sh, -c, 'n=$(cat count 2>/dev/null || echo 0); n=$((n+1)); echo $n > count; echo try $n; [ $n -ge 3 ]']
    required: true
    restart: on-failure
    max_restarts: 10
    restart_delay_s: 0
)",
                           d.path);
  // The script counts in its working directory, the launcher's.
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(d.path);
  const Captured c = run_captured(g);
  std::filesystem::current_path(cwd);
  EXPECT_EQ(c.result.exit_code, 0) << c.err;
  EXPECT_EQ(c.out, "[w]      try 1\n[w]      try 2\n[w]      try 3\n");
  EXPECT_NE(c.err.find("required process 'w' exited (exit code 0, after 2 restarts)"), std::string::npos) << c.err;
}

TEST(ProcessSupervisor, RestartAlwaysRestartsAfterSuccessToo) {
  const Graph g = graph_of(R"(
graph: g
processes:
  - {name: t, command: [/bin/sh, -c, 'echo tick'], required: true, restart: always, max_restarts: 2, restart_delay_s: 0}
)");
  const Captured c = run_captured(g);
  EXPECT_EQ(c.result.exit_code, 0) << c.err;
  EXPECT_EQ(count_of(c.out, "tick"), 3);
}

TEST(ProcessSupervisor, ACrashLoopBacksOff) {
  const Graph g = graph_of(R"(
graph: g
processes:
  - {name: crash, command: [/bin/sh, -c, 'echo up; exit 1'], restart: always, restart_delay_s: 0}
)");
  RunOptions o;
  o.duration_s = 3.0;
  const Captured c = run_captured(g, o);
  // Without the back-off a 0 s delay restarted hundreds of times in this window.
  EXPECT_LE(count_of(c.out, "up"), 12) << c.err;
  EXPECT_GE(count_of(c.out, "up"), 5) << c.err;
  EXPECT_NE(c.err.find("(backing off: it ended within 1 s of starting 4 times in a row)"), std::string::npos) << c.err;
}

TEST(ProcessSupervisor, AStoppedProcessIsKilledAndItsPolicyApplies) {
  const Graph g = graph_of(R"(
graph: g
processes:
  - {name: hang, command: [/bin/sh, -c, 'echo pid=$$; kill -STOP $$; echo never'], required: true}
)");
  const Captured c = run_captured(g);
  EXPECT_EQ(c.result.exit_code, 1) << c.err;
  EXPECT_NE(c.err.find("hang has been stopped (SIGSTOP?) for 3 s: killing it"), std::string::npos) << c.err;
  EXPECT_EQ(c.result.error, "required process 'hang' failed (killed by SIGKILL)");
  EXPECT_LT(c.seconds, 6.0);
}

TEST(ProcessSupervisor, ARequiredProcessThatFailsStopsTheGraphAndNamesIt) {
  const Graph g = graph_of(R"(
graph: g
processes:
  - {name: steady, command: [/bin/sh, -c, 'echo pid=$$; exec sleep 30']}
  - {name: bad, command: [/bin/sh, -c, 'sleep 0.2; echo dying; exit 4'], required: true,
     restart: on-failure, max_restarts: 1, restart_delay_s: 0}
)");
  const Captured c = run_captured(g);
  EXPECT_EQ(c.result.exit_code, 1);
  EXPECT_EQ(c.result.error, "required process 'bad' failed (exit code 4, after 1 restart, no restarts left)");
  EXPECT_EQ(count_of(c.out, "[bad]    dying"), 2);
  EXPECT_NE(c.err.find("stopping the graph: required process 'bad' failed"), std::string::npos) << c.err;
  EXPECT_NE(c.err.find("steady stopped (killed by SIGINT)"), std::string::npos) << c.err;
  EXPECT_LT(c.seconds, 2.0);  // SIGINT was enough: no grace period spent
  for (pid_t pid : pids_in(c.out)) EXPECT_FALSE(alive(pid)) << pid;
}

TEST(ProcessSupervisor, ARequiredProcessKilledByASignalIsAFailure) {
  const Graph g = graph_of("graph: g\nprocesses: [{name: k, command: [/bin/sh, -c, 'kill -9 $$'], required: true}]");
  const Captured c = run_captured(g);
  EXPECT_EQ(c.result.exit_code, 1);
  EXPECT_EQ(c.result.error, "required process 'k' failed (killed by SIGKILL)");
}

TEST(ProcessSupervisor, ARequiredProcessThatExitsZeroEndsTheGraphCleanly) {
  const Graph g = graph_of(R"(
graph: g
processes:
  - {name: long, command: [/bin/sh, -c, 'echo pid=$$; exec sleep 30']}
  - {name: job, command: [/bin/sh, -c, 'sleep 0.1'], required: true}
)");
  const Captured c = run_captured(g);
  EXPECT_EQ(c.result.exit_code, 0) << c.err;
  EXPECT_TRUE(c.result.error.empty());
  EXPECT_NE(c.err.find("stopping the graph: required process 'job' exited (exit code 0)"), std::string::npos);
  EXPECT_LT(c.seconds, 2.0);
  for (pid_t pid : pids_in(c.out)) EXPECT_FALSE(alive(pid)) << pid;
}

TEST(ProcessSupervisor, AFailedExecIsReportedAsAFailure) {
  TempDir d;
  test::write_text(d.file("notexec"), "x");
  const Graph g = graph_of("graph: g\nprocesses: [{name: x, command: [" + d.file("notexec") + "], required: true}]");
  const Captured c = run_captured(g);
  EXPECT_EQ(c.result.exit_code, 1);
  EXPECT_EQ(c.result.error, "required process 'x' failed (exit code 127)");
  EXPECT_NE(c.err.find("[x]      pogo launch: cannot execute '" + d.file("notexec") + "': Permission denied"),
            std::string::npos)
      << c.err;
}

TEST(ProcessSupervisor, DurationStopsTheGraphCleanly) {
  const Graph g = graph_of(R"(
graph: g
processes:
  - {name: a, command: [/bin/sh, -c, 'echo pid=$$; exec sleep 30'], required: true}
  - {name: b, command: [/bin/sh, -c, 'echo pid=$$; while :; do sleep 0.05; done']}
)");
  const Captured c = run_captured(g, for_seconds(0.4));
  EXPECT_EQ(c.result.exit_code, 0) << c.err;
  EXPECT_GE(c.seconds, 0.4);
  EXPECT_LT(c.seconds, 1.5);
  EXPECT_NE(c.err.find("stopping the graph: --duration 0.4 s reached"), std::string::npos) << c.err;
  const auto pids = pids_in(c.out);
  EXPECT_EQ(pids.size(), 2u);
  for (pid_t pid : pids) EXPECT_FALSE(alive(pid)) << pid;
}

TEST(ProcessSupervisor, StartAfterWaitsForTheProcessAndTheDelay) {
  const Graph g = graph_of(R"y(
graph: g
processes:
  - {name: c, command: [/bin/sh, -c, 'echo "t=$(date +%s%N)"; exec sleep 30'], start_after: {process: b}}
  - {name: b, command: [/bin/sh, -c, 'echo "t=$(date +%s%N)"; exec sleep 30'], start_after: {process: a, delay_s: 0.3}}
  - {name: a, command: [/bin/sh, -c, 'echo "t=$(date +%s%N)"; exec sleep 30']}
)y");
  const double t0 = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  const Captured c = run_captured(g, for_seconds(0.7), true);
  EXPECT_EQ(c.result.exit_code, 0) << c.out;
  const auto started = [&](const std::string& name) { return c.out.find("[launch] " + name + " started"); };
  const auto a = started("a"), b = started("b"), cc = started("c");
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos) << c.out;
  ASSERT_NE(cc, std::string::npos) << c.out;
  EXPECT_LT(a, b);
  EXPECT_LT(b, cc);
  const auto time_of = [&](const std::string& name) {
    std::smatch m;
    const std::regex re("\\[" + name + "\\] +t=([0-9]+)");
    EXPECT_TRUE(std::regex_search(c.out, m, re)) << name;
    return std::stod(m[1].str()) * 1e-9;
  };
  // a starts at once, b 0.3 s after a has started (a has no ready_line), c right after b.
  EXPECT_GE(time_of("b") - t0, 0.3);
  EXPECT_LT(time_of("c") - time_of("b"), 0.3);
}

TEST(ProcessSupervisor, ReadyLineMarksTheProcessReadyForThoseThatStartAfterIt) {
  const Graph g = graph_of(R"(
graph: g
processes:
  - name: server
    command: [/bin/sh, -c, 'echo booting; sleep 0.2; echo "listening on 7400" >&2; exec sleep 30']
    ready_line: "listening on [0-9]+"
  - {name: client, command: [/bin/sh, -c, 'echo connecting; exec sleep 30'], start_after: {process: server}}
)");
  const Captured c = run_captured(g, for_seconds(0.6), true);
  EXPECT_EQ(c.result.exit_code, 0) << c.out;
  const auto listening = c.out.find("[server] listening on 7400");
  const auto ready = c.out.find("[launch] server is ready (");
  const auto started = c.out.find("[launch] client started");
  const auto connecting = c.out.find("[client] connecting");
  ASSERT_NE(listening, std::string::npos) << c.out;
  ASSERT_NE(connecting, std::string::npos) << c.out;
  EXPECT_LT(c.out.find("[server] booting"), listening);
  EXPECT_LT(listening, ready);
  EXPECT_LT(ready, started);
  EXPECT_LT(started, connecting);
}

TEST(ProcessSupervisor, AProcessWaitingForOneThatEndedUnreadyNeverStarts) {
  const Graph g = graph_of(R"(
graph: g
processes:
  - {name: server, command: [/bin/sh, -c, 'echo not the line'], ready_line: "^ready$"}
  - {name: client, command: [/bin/sh, -c, 'echo started'], start_after: {process: server}, required: true}
)");
  const Captured c = run_captured(g);
  EXPECT_EQ(c.result.exit_code, 1);
  EXPECT_EQ(c.result.error, "required process client cannot start: 'server' ended before it was ready");
  EXPECT_EQ(c.out.find("[client]"), std::string::npos);
}

TEST(ProcessSupervisor, EnvironmentIsTheLaunchersPlusTheGraphsPlusTheProcesss) {
  ::setenv("POGO_LAUNCH_TEST_INHERITED", "inh", 1);
  const Graph g = graph_of(R"(
graph: g
env: {GLOBAL: g, OVER: graph, PORT: 7400}
processes:
  - name: a
    command: [/bin/sh, -c, 'echo "$GLOBAL $LOCAL $OVER $PORT $POGO_LAUNCH_TEST_INHERITED"']
    env: {LOCAL: l, OVER: proc}
  - {name: b, command: [/bin/sh, -c, 'echo "$GLOBAL ${LOCAL:-unset} $OVER"']}
)");
  const Captured c = run_captured(g);
  ::unsetenv("POGO_LAUNCH_TEST_INHERITED");
  EXPECT_NE(c.out.find("[a]      g l proc 7400 inh\n"), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("[b]      g unset graph\n"), std::string::npos) << c.out;
}

TEST(ProcessSupervisor, OnlyAndSkipStartASubset) {
  const std::string yaml = R"(
graph: g
processes:
  - {name: a, command: [/bin/sh, -c, 'echo I am a']}
  - {name: b, command: [/bin/sh, -c, 'echo I am b'], start_after: {process: a}}
  - {name: c, command: [/bin/sh, -c, 'echo I am c']}
)";
  const Captured only = run_captured(graph_of(yaml, "/tmp", {"b"}));
  EXPECT_EQ(only.out, "[b]      I am b\n");  // a is not started: nothing to wait for
  EXPECT_NE(only.err.find("b: 'a' is not started, nothing to wait for"), std::string::npos) << only.err;
  EXPECT_NE(only.err.find("not started: a c"), std::string::npos) << only.err;
  const Captured skip = run_captured(graph_of(yaml, "/tmp", {}, {"b"}));
  EXPECT_NE(skip.out.find("I am a"), std::string::npos);
  EXPECT_NE(skip.out.find("I am c"), std::string::npos);
  EXPECT_EQ(skip.out.find("I am b"), std::string::npos);
}

// Three children that need each step of the stop: one dies of SIGINT (its grandchild, started in
// the background, ignores SIGINT and goes with the rest of its group), one ignores SIGINT, one
// ignores SIGINT and SIGTERM.
const char* const kStubborn = R"(
graph: g
grace_period_s: 0.6
processes:
  - {name: polite, command: [/bin/sh, -c, 'echo pid=$$; sleep 30 & echo pid=$!; wait']}
  - {name: deaf, command: [/bin/sh, -c, 'trap "" INT; echo pid=$$; while :; do sleep 0.05; done']}
  - {name: stubborn, command: [/bin/sh, -c, 'trap "" INT TERM; echo pid=$$; while :; do sleep 0.05; done']}
)";

TEST(ProcessSupervisor, SigintStopsEveryChildWithSigtermAndSigkillAfterTheGrace) {
  TempDir d;
  const pid_t launcher = fork_launcher(graph_of(kStubborn), d);
  ASSERT_TRUE(wait_until([&] { return pids_in(read_text(d.file("out"))).size() == 4; }, 3.0));
  const auto pids = pids_in(read_text(d.file("out")));
  for (pid_t pid : pids) EXPECT_TRUE(alive(pid)) << pid;
  const auto t0 = Clock::now();
  ::kill(launcher, SIGINT);
  EXPECT_EQ(wait_exit(launcher, 5.0), 130);
  const double took = since(t0);
  EXPECT_GE(took, 0.6);  // the stubborn one needed SIGKILL
  EXPECT_LT(took, 2.0);
  for (pid_t pid : pids) EXPECT_FALSE(alive(pid)) << pid;
  const std::string err = read_text(d.file("err"));
  EXPECT_NE(err.find("stopping the graph: SIGINT received"), std::string::npos) << err;
  EXPECT_NE(err.find("SIGINT to polite deaf stubborn"), std::string::npos) << err;
  EXPECT_NE(err.find("polite stopped (killed by SIGINT)"), std::string::npos) << err;
  EXPECT_NE(err.find("SIGTERM to deaf stubborn"), std::string::npos) << err;
  EXPECT_NE(err.find("SIGKILL to stubborn"), std::string::npos) << err;
  EXPECT_NE(err.find("stubborn stopped (killed by SIGKILL)"), std::string::npos) << err;
}

TEST(ProcessSupervisor, SigtermStopsTheGraphWithExitZeroAndASecondSignalEscalates) {
  TempDir d;
  RunOptions o;
  o.grace_period_s = 20.0;  // only the second signal can make this quick
  const pid_t launcher = fork_launcher(graph_of(kStubborn), d, o);
  ASSERT_TRUE(wait_until([&] { return pids_in(read_text(d.file("out"))).size() == 4; }, 3.0));
  const auto pids = pids_in(read_text(d.file("out")));
  ::kill(launcher, SIGTERM);
  ASSERT_TRUE(wait_until([&] { return read_text(d.file("err")).find("SIGINT to") != std::string::npos; }, 2.0));
  ::kill(launcher, SIGTERM);
  ASSERT_TRUE(wait_until([&] { return read_text(d.file("err")).find("SIGTERM to") != std::string::npos; }, 2.0));
  ::kill(launcher, SIGTERM);
  EXPECT_EQ(wait_exit(launcher, 3.0), 0);
  for (pid_t pid : pids) EXPECT_FALSE(alive(pid)) << pid;
}

TEST(ProcessSupervisor, NoOrphansWhenTheLauncherIsSigkilled) {
  // Become a subreaper so that the orphans come to this test to be reaped (and checked).
  ::prctl(PR_SET_CHILD_SUBREAPER, 1, 0, 0, 0);
  TempDir d;
  const pid_t launcher = fork_launcher(graph_of(kStubborn), d);
  ASSERT_TRUE(wait_until([&] { return pids_in(read_text(d.file("out"))).size() == 4; }, 3.0));
  const auto pids = pids_in(read_text(d.file("out")));
  ::kill(launcher, SIGKILL);
  EXPECT_EQ(wait_exit(launcher, 2.0), 128 + SIGKILL);
  const bool gone = wait_until(
      [&] {
        while (::waitpid(-1, nullptr, WNOHANG) > 0) {
        }
        for (pid_t pid : pids) {
          if (alive(pid)) return false;
        }
        return true;
      },
      2.0);
  EXPECT_TRUE(gone);
  for (pid_t pid : pids) EXPECT_FALSE(alive(pid)) << pid;
  ::prctl(PR_SET_CHILD_SUBREAPER, 0, 0, 0, 0);
}

}  // namespace
}  // namespace pogo::launch
