// `pogo launch` as a user meets it: the real binary, its exit codes and its one-line errors.
#include <gtest/gtest.h>

#include <signal.h>

#include <regex>
#include <string>
#include <vector>

#include "launch_test_support.hpp"

namespace pogo::launch {
namespace {

using namespace test;

using CliRun = pogo::test_support::Finished;

// Runs POGO_BIN with the arguments; `after_start`, if given, runs with the pid while it runs.
CliRun pogo(const std::vector<std::string>& args, const TempDir& d,
            const std::function<void(pid_t)>& after_start = nullptr) {
  return pogo::test_support::run_to_end(POGO_BIN, args, d, 10.0, after_start);
}

const char* const kGraph = R"(graph: cli
processes:
  - {name: echo, command: [sh, -c, 'echo "$0 $1 from $PWD_OK in $POGO_GRAPH_ID"; exec sleep 30', zero], env: {PWD_OK: here}}
  - {name: other, command: [sh, -c, 'echo other; exec sleep 30']}
  - {name: recorder, command: [pogo_recorder_not_built_yet], enabled: false}
)";

TEST(Cli, RunsTheGraphForADurationWithOnlyAndSet) {
  TempDir d;
  write_text(d.file("g.yaml"), kGraph);
  const CliRun r = pogo({"launch", d.file("g.yaml"), "--duration", "0.3", "--only", "echo", "--set", "echo.args+=one"}, d);
  EXPECT_EQ(r.code, 0) << r.err;
  // The run's graph id, in the log and in every process's environment (the key of the state it leaves on disk).
  std::smatch id;
  ASSERT_TRUE(std::regex_search(r.err, id, std::regex("\\[launch\\] graph 'cli' \\(" + d.file("g.yaml") +
                                                      "\\): 1 process; graph id (cli-[0-9a-f]{16}); not started: other recorder")))
      << r.err;
  EXPECT_EQ(r.out, "[echo]   zero one from here in " + id[1].str() + "\n");
}

TEST(Cli, SigintGivesExit130) {
  TempDir d;
  write_text(d.file("g.yaml"), kGraph);
  const CliRun r = pogo({"launch", "--skip", "other", d.file("g.yaml")}, d, [&](pid_t pid) {
    wait_until([&] { return read_text(d.file("cli.out")).find("zero") != std::string::npos; }, 3.0);
    ::kill(pid, SIGINT);
  });
  EXPECT_EQ(r.code, 130) << r.err;
  EXPECT_NE(r.err.find("stopping the graph: SIGINT received"), std::string::npos) << r.err;
}

void expect_one_line_error(const CliRun& r, int code, const std::string& what) {
  EXPECT_EQ(r.code, code) << r.err;
  EXPECT_EQ(r.err.rfind("pogo: error: ", 0), 0u) << r.err;
  EXPECT_EQ(count_of(r.err, "\n"), 1) << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
}

TEST(Cli, ABadFileIsAOneLineErrorWithExit2) {
  TempDir d;
  write_text(d.file("bad.yaml"), "graph: g\nprocesses: [{name: a, command: [sh], restart: often}]\n");
  expect_one_line_error(pogo({"launch", d.file("bad.yaml")}, d), 2,
                        "bad.yaml: key 'processes[a].restart': must be one of never, on-failure, always, got 'often'");
  expect_one_line_error(pogo({"launch", d.file("none.yaml")}, d), 2, "cannot open the launch file");
  write_text(d.file("g.yaml"), kGraph);
  expect_one_line_error(pogo({"launch", d.file("g.yaml"), "--only", "nope"}, d), 2, "--only: no process named 'nope'");
  expect_one_line_error(pogo({"launch", d.file("g.yaml"), "--duration", "-1"}, d), 2, "--duration");
}

TEST(Cli, ARequiredFailureIsExit1NamingTheProcess) {
  TempDir d;
  write_text(d.file("f.yaml"), "graph: g\nprocesses: [{name: boom, command: [sh, -c, 'exit 4'], required: true}]\n");
  const CliRun r = pogo({"launch", d.file("f.yaml")}, d);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("\npogo: error: required process 'boom' failed (exit code 4)\n"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace pogo::launch
