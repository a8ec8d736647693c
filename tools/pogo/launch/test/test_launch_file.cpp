// Launch files: the full format parses with its defaults; every kind of bad key is an error naming
// the file and the key; selection (--only/--skip), --set and the executable look-up.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "launch_test_support.hpp"
#include "pogo/config/install_paths.hpp"
#include "pogo/config/param_file.hpp"
#include "pogo/launch/launch_file.hpp"

namespace pogo::launch {
namespace {

using config::ParamError;
using test::TempDir;

const char* const kFull = R"(
graph: demo
grace_period_s: 2
env: {DOMAIN: 7, MODE: sim}
processes:
  - name: emulator
    command: [./bin/emu, --params, ./params/x.yaml, rel/y.yaml]
    required: true
    restart: on-failure
    max_restarts: 3
    restart_delay_s: 0.5
    ready_line: "listening on [0-9]+"
    env: {MODE: hil, EXTRA: "a b"}
  - name: controller
    command: [sh, -c, "exec sleep 1"]
    start_after: {process: emulator, delay_s: 0.25}
  - name: recorder
    command: [pogo_recorder_not_built_yet, --out, ./runs]
    enabled: false
)";

TEST(LaunchFile, TheFullFormatParsesWithItsDefaults) {
  const LaunchFile f = parse_launch_file(kFull, "demo.yaml", "/srv/graphs");
  EXPECT_EQ(f.graph, "demo");
  EXPECT_EQ(f.file, "demo.yaml");
  EXPECT_DOUBLE_EQ(f.grace_period_s, 2.0);
  ASSERT_EQ(f.processes.size(), 3u);

  const ProcessSpec& e = f.processes[0];
  EXPECT_EQ(e.name, "emulator");
  // "./" is the launch file's folder; other relative paths are left alone.
  EXPECT_EQ(e.command, (std::vector<std::string>{"/srv/graphs/bin/emu", "--params", "/srv/graphs/params/x.yaml",
                                                 "rel/y.yaml"}));
  EXPECT_TRUE(e.required);
  EXPECT_EQ(e.restart, Restart::kOnFailure);
  ASSERT_TRUE(e.max_restarts.has_value());
  EXPECT_EQ(*e.max_restarts, 3);
  EXPECT_DOUBLE_EQ(e.restart_delay_s, 0.5);
  EXPECT_EQ(e.ready_line.value_or(""), "listening on [0-9]+");
  using Env = std::vector<std::pair<std::string, std::string>>;
  EXPECT_EQ(e.env, (Env{{"DOMAIN", "7"}, {"MODE", "hil"}, {"EXTRA", "a b"}}));

  const ProcessSpec& c = f.processes[1];
  EXPECT_FALSE(c.required);
  EXPECT_TRUE(c.enabled);
  EXPECT_EQ(c.restart, Restart::kNever);
  EXPECT_FALSE(c.max_restarts.has_value());
  EXPECT_DOUBLE_EQ(c.restart_delay_s, 1.0);
  EXPECT_FALSE(c.ready_line.has_value());
  ASSERT_TRUE(c.start_after.has_value());
  EXPECT_EQ(c.start_after->process, "emulator");
  EXPECT_DOUBLE_EQ(c.start_after->delay_s, 0.25);
  EXPECT_EQ(c.env, (Env{{"DOMAIN", "7"}, {"MODE", "sim"}}));

  EXPECT_FALSE(f.processes[2].enabled);
  EXPECT_EQ(f.processes[2].command.back(), "/srv/graphs/runs");
}

TEST(LaunchFile, DefaultGracePeriodIsFiveSeconds) {
  const LaunchFile f = parse_launch_file("graph: g\nprocesses: [{name: a, command: [x]}]", "t.yaml", "/");
  EXPECT_DOUBLE_EQ(f.grace_period_s, 5.0);
}

TEST(LaunchFile, LoadResolvesDotPathsAgainstTheFilesFolder) {
  TempDir d;
  test::write_text(d.file("g.yaml"), "graph: g\nprocesses: [{name: a, command: [/bin/true, ./p.yaml]}]\n");
  const LaunchFile f = load_launch_file(d.file("g.yaml"));
  EXPECT_EQ(f.processes[0].command[1], (d.path / "p.yaml").string());
  try {
    load_launch_file(d.file("missing.yaml"));
    FAIL() << "no error";
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.yaml: cannot open the launch file"), std::string::npos) << e.what();
  }
}

struct BadCase {
  std::string yaml;
  std::string error;
};

class LaunchFileErrors : public ::testing::TestWithParam<BadCase> {};

TEST_P(LaunchFileErrors, NameTheFileAndTheKey) {
  try {
    parse_launch_file(GetParam().yaml, "test.yaml", "/tmp");
    FAIL() << "no error for:\n" << GetParam().yaml;
  } catch (const ParamError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("test.yaml: ", 0), 0u) << what;
    EXPECT_NE(what.find(GetParam().error), std::string::npos) << what;
  }
}

const std::string kA = "graph: g\nprocesses:\n  - name: a\n    command: [/bin/true]\n";

INSTANTIATE_TEST_SUITE_P(
    Keys, LaunchFileErrors,
    ::testing::Values(
        BadCase{"processes: [{name: a, command: [x]}]", "key 'graph': missing"},
        BadCase{"graph: g\nprocesses: []", "key 'processes': must be a non-empty list"},
        BadCase{"graph: g", "key 'processes': missing"},
        BadCase{kA + "colour: red\n", "key 'colour': unknown key"},
        BadCase{kA + "grace_period_s: -1\n", "key 'grace_period_s': must not be negative, got -1"},
        BadCase{kA + "env: {1X: y}\n", "key 'env.1X': not a valid environment variable name"},
        BadCase{kA + "env: [A, B]\n", "key 'env': must be a mapping"},
        BadCase{"graph: g\nprocesses: [{command: [x]}]", "key 'processes[0].name': missing"},
        BadCase{"graph: g\nprocesses: [{name: 'a b', command: [x]}]", "key 'processes[0].name': must be letters"},
        BadCase{"graph: g\nprocesses: [{name: launch, command: [x]}]", "key 'processes[0].name': 'launch' is reserved"},
        BadCase{"graph: g\nprocesses: [nope]", "key 'processes[0]': must be a mapping"},
        BadCase{kA + "  - name: a\n    command: [y]\n", "key 'processes[1].name': 'a' is already the name"},
        BadCase{"graph: g\nprocesses: [{name: a}]", "key 'processes[a].command': missing"},
        BadCase{"graph: g\nprocesses: [{name: a, command: 'sleep 1'}]", "key 'processes[a].command': must be a non-empty list"},
        BadCase{"graph: g\nprocesses: [{name: a, command: []}]", "key 'processes[a].command': must be a non-empty list"},
        BadCase{kA + "    restrat: always\n", "key 'processes[a].restrat': unknown key"},
        BadCase{kA + "    restart: often\n",
                "key 'processes[a].restart': must be one of never, on-failure, always, got 'often'"},
        BadCase{kA + "    restart: always\n    max_restarts: -1\n",
                "key 'processes[a].max_restarts': must be in [0, 1e+06], got -1"},
        BadCase{kA + "    restart: always\n    max_restarts: 1.5\n", "key 'processes[a].max_restarts': must be a whole number"},
        BadCase{kA + "    restart: always\n    restart_delay_s: -0.1\n",
                "key 'processes[a].restart_delay_s': must not be negative"},
        BadCase{kA + "    max_restarts: 2\n", "key 'processes[a].max_restarts': has no effect with restart: never"},
        BadCase{kA + "    required: yes\n", "key 'processes[a].required': must be one of true, false, got 'yes'"},
        BadCase{kA + "    enabled: 0\n", "key 'processes[a].enabled': must be one of true, false"},
        BadCase{kA + "    env: {X: [1, 2]}\n", "key 'processes[a].env.X': must be a single value"},
        BadCase{kA + "    ready_line: '(['\n", "key 'processes[a].ready_line': not a valid regular expression"},
        BadCase{kA + "    start_after: a\n", "key 'processes[a].start_after': must be a mapping"},
        BadCase{kA + "    start_after: {process: a}\n", "key 'processes[a].start_after.process': a process cannot start after itself"},
        BadCase{kA + "    start_after: {process: zz}\n", "key 'processes[a].start_after.process': no process named 'zz'"},
        BadCase{kA + "    start_after: {delay_s: 1}\n", "key 'processes[a].start_after.process': missing"},
        BadCase{kA + "  - {name: b, command: [x], start_after: {process: a, delay: 1}}\n",
                "key 'processes[b].start_after.delay': unknown key"},
        BadCase{kA + "  - {name: b, command: [x], start_after: {process: a, delay_s: -2}}\n",
                "key 'processes[b].start_after.delay_s': must not be negative"},
        BadCase{"graph: g\nprocesses:\n  - {name: a, command: [x], start_after: {process: b}}\n"
                "  - {name: b, command: [x], start_after: {process: a}}\n",
                "key 'processes[a].start_after.process': start_after cycle a -> b -> a"},
        BadCase{"graph: [unclosed", "not valid YAML"},
        BadCase{"- a\n- b\n", "the file must be a mapping"}));

TEST(LaunchSelect, OnlyAndSkipChooseTheProcessesAndDisabledOnesAreNotStarted) {
  const LaunchFile f = parse_launch_file(
      "graph: g\nprocesses:\n  - {name: a, command: [/bin/true]}\n  - {name: b, command: [/bin/true]}\n"
      "  - {name: c, command: [/bin/true]}\n  - {name: rec, command: [not_built_yet], enabled: false}\n",
      "t.yaml", "/tmp");
  const auto names = [](const Graph& g) {
    std::vector<std::string> n;
    for (const auto& p : g.processes) n.push_back(p.name);
    return n;
  };
  using V = std::vector<std::string>;
  const Graph all = select_graph(f, {}, {}, "");
  EXPECT_EQ(names(all), (V{"a", "b", "c"}));
  EXPECT_EQ(all.not_started, (V{"rec"}));
  EXPECT_EQ(names(select_graph(f, {"c", "a"}, {}, "")), (V{"a", "c"}));
  EXPECT_EQ(names(select_graph(f, {}, {"b"}, "")), (V{"a", "c"}));
  EXPECT_EQ(names(select_graph(f, {"a", "b"}, {"a"}, "")), (V{"b"}));

  const auto error = [&](const V& only, const V& skip) {
    try {
      select_graph(f, only, skip, "");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error({"zz"}, {}), "--only: no process named 'zz' in t.yaml");
  EXPECT_EQ(error({}, {"zz"}), "--skip: no process named 'zz' in t.yaml");
  EXPECT_EQ(error({"rec"}, {}), "--only: process 'rec' is disabled (enabled: false) in t.yaml");
  EXPECT_EQ(error({}, {"a", "b", "c"}), "t.yaml: no process left to start");
}

TEST(LaunchSelect, AnExecutableThatIsNotFoundIsAnErrorNamingTheKey) {
  const LaunchFile f = parse_launch_file("graph: g\nprocesses: [{name: a, command: [no-such-exe-xyz]}]", "t.yaml", "/");
  try {
    select_graph(f, {}, {}, "/nonexistent/bin");
    FAIL() << "no error";
  } catch (const ParamError& e) {
    EXPECT_STREQ(e.what(),
                 "t.yaml: key 'processes[a].command': executable 'no-such-exe-xyz' not found in /nonexistent/bin or PATH");
  }
}

TEST(LaunchSelect, ExecutablesAreLookedUpInTheToolsFolderThenInPath) {
  TempDir d;
  const auto make = [&](const std::string& name, mode_t mode) {
    test::write_text(d.file(name), "#!/bin/sh\n");
    ::chmod(d.file(name).c_str(), mode);
  };
  make("mytool", 0755);
  make("sh", 0755);       // shadows PATH's sh
  make("notexec", 0644);  // not executable: skipped
  EXPECT_EQ(resolve_executable("mytool", d.path), d.file("mytool"));
  EXPECT_EQ(resolve_executable("sh", d.path), d.file("sh"));
  const std::string sh = resolve_executable("sh", "");
  EXPECT_TRUE(sh.size() > 3 && sh.substr(sh.size() - 3) == "/sh") << sh;
  EXPECT_EQ(resolve_executable("notexec", d.path), "");
  EXPECT_EQ(resolve_executable("./rel/x", d.path), "./rel/x");  // with a slash: as it is
  EXPECT_FALSE(config::executable_dir().empty());
}

TEST(LaunchSet, ArgsAreAppendedToTheNamedProcess) {
  LaunchFile f = parse_launch_file("graph: g\nprocesses: [{name: a, command: [x, y]}]", "t.yaml", "/");
  apply_set(f, "a.args+=--seed");
  apply_set(f, "a.args+=k=v");
  EXPECT_EQ(f.processes[0].command, (std::vector<std::string>{"x", "y", "--seed", "k=v"}));
  EXPECT_THROW(apply_set(f, "zz.args+=1"), std::invalid_argument);
  EXPECT_THROW(apply_set(f, "a.args=1"), std::invalid_argument);
}

}  // namespace
}  // namespace pogo::launch

namespace pogo::launch {
namespace {

TEST(LaunchIdentity, DomainAndPortsAreSubstitutedAndEveryProcessGetsTheDomain) {
  LaunchFile f = parse_launch_file(R"yaml(
graph: g
domain: 3
processes:
  - {name: emu, command: [emu, --natnet-port, "$(port 1510)", "--set", "crtp=$(port 19950)", "d$(domain)-$(port 1)"]}
  - {name: ctl, command: [ctl], env: {POGO_DOMAIN: "9"}}
)yaml",
                                   "t.yaml", "/");
  ASSERT_EQ(f.domain, 3);
  apply_identity(f, *f.domain);
  const auto& emu = *f.find("emu");
  EXPECT_EQ(emu.command[2], std::to_string(1510 + 3 * kPortsPerDomain));
  EXPECT_EQ(emu.command[4], "crtp=" + std::to_string(19950 + 3 * kPortsPerDomain));
  EXPECT_EQ(emu.command[5], "d3-" + std::to_string(1 + 3 * kPortsPerDomain));
  // The graph's domain is the last word on POGO_DOMAIN, over a process's own env.
  for (const auto& p : f.processes) EXPECT_EQ(p.env.back(), (std::pair<std::string, std::string>("POGO_DOMAIN", "3")));
}

TEST(LaunchIdentity, DomainZeroKeepsTheShippedPorts) {
  LaunchFile f = parse_launch_file("graph: g\nprocesses: [{name: a, command: [x, \"$(port 1510)\"]}]", "t.yaml", "/");
  EXPECT_FALSE(f.domain);
  apply_identity(f, 0);
  EXPECT_EQ(f.processes[0].command[1], "1510");
}

TEST(LaunchIdentity, RunsBecomesTheFolderForRecordings) {
  LaunchFile f = parse_launch_file("graph: g\nprocesses: [{name: r, command: [x, --out, \"$(runs)\", \"$(runs)/a\"]}]", "t.yaml", "/");
  apply_identity(f, 3, "/data/flights");
  EXPECT_EQ(f.processes[0].command[2], "/data/flights");
  EXPECT_EQ(f.processes[0].command[3], "/data/flights/a");
}

TEST(LaunchIdentity, UnknownSubstitutionsAndPortsOutOfRangeAreErrorsNamingTheElement) {
  LaunchFile f = parse_launch_file("graph: g\nprocesses: [{name: a, command: [x, \"$(prot 1510)\"]}]", "t.yaml", "/");
  try {
    apply_identity(f, 0);
    FAIL() << "an unknown substitution was accepted";
  } catch (const config::ParamError& e) {
    EXPECT_EQ(std::string(e.what()), "t.yaml: key 'processes[a].command[1]': unknown substitution '$(prot 1510)' (known: $(domain), $(port N), $(runs), $(address HOST))");
  }
  LaunchFile g = parse_launch_file("graph: g\nprocesses: [{name: a, command: [x, \"$(port 65000)\"]}]", "t.yaml", "/");
  EXPECT_THROW(apply_identity(g, 10), config::ParamError);
  EXPECT_THROW(parse_launch_file("graph: g\ndomain: 233\nprocesses: [{name: a, command: [x]}]", "t.yaml", "/"), config::ParamError);
}

}  // namespace
}  // namespace pogo::launch
