// Parsing and validation of launch files; the format is documented in launch_file.hpp.
#include "pogo/launch/launch_file.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <regex>
#include <set>
#include <stdexcept>
#include <system_error>

namespace pogo::launch {
namespace {

using config::ParamError;
using config::Section;

// The Section API reads numbers, words and sub-mappings; launch files also hold strings, lists of
// strings and optional keys. Reader keeps a Section for those reads and for every error message (so
// the wording and the "FILE: key 'a.b': ..." form are the parameter files'), and tracks the keys it
// has consumed itself so that finish() can reject unknown keys whichever way a key was read.
class Reader {
 public:
  Reader(const YAML::Node& node, std::string file, std::string prefix)
      : node_(node), section_(node, file, prefix), file_(std::move(file)), prefix_(std::move(prefix)) {}

  bool has(std::string_view key) const {
    const YAML::Node n = node_[std::string(key)];
    return n.IsDefined() && !n.IsNull();
  }

  [[noreturn]] void fail(std::string_view key, std::string_view what) const { section_.fail(key, what); }

  std::string string(std::string_view key) {
    const YAML::Node n = require(key);
    if (!n.IsScalar()) fail(key, "must be a string");
    if (n.Scalar().empty()) fail(key, "must not be empty");
    return n.Scalar();
  }

  std::vector<std::string> strings(std::string_view key, std::string_view what) {
    const YAML::Node n = require(key);
    if (!n.IsSequence() || n.size() == 0) fail(key, what);
    std::vector<std::string> out;
    for (const auto& item : n) {
      if (!item.IsScalar() || item.Scalar().empty()) fail(key, what);
      out.push_back(item.Scalar());
    }
    return out;
  }

  std::vector<std::pair<std::string, std::string>> string_map(std::string_view key) {
    const YAML::Node n = require(key);
    if (!n.IsMap()) fail(key, "must be a mapping of names to values");
    static const std::regex kName("[A-Za-z_][A-Za-z0-9_]*");
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& kv : n) {
      const std::string name = kv.first.Scalar();
      const std::string sub = std::string(key) + "." + name;
      if (!std::regex_match(name, kName)) fail(sub, "not a valid environment variable name");
      if (!kv.second.IsScalar()) fail(sub, "must be a single value");
      out.emplace_back(name, kv.second.Scalar());
    }
    return out;
  }

  bool boolean(std::string_view key) {
    mark(key);
    return section_.choice(key, {"true", "false"}) == "true";
  }
  std::string choice(std::string_view key, const std::vector<std::string>& allowed) {
    mark(key);
    return section_.choice(key, allowed);
  }
  double nonneg(std::string_view key) {
    mark(key);
    return section_.nonneg(key);
  }
  int integer_in_range(std::string_view key, int lo, int hi) {
    mark(key);
    return section_.integer_in_range(key, lo, hi);
  }
  int count(std::string_view key) {
    const double v = nonneg(key);
    if (v != std::floor(v) || v > 1e6) fail(key, "must be a whole number up to 1000000");
    return static_cast<int>(v);
  }
  Reader sub(std::string_view key) {
    mark(key);
    section_.section(key);  // validates that it is a mapping
    return Reader(node_[std::string(key)], file_, full(key));
  }
  YAML::Node raw(std::string_view key) { return require(key); }

  void finish() const {
    for (const auto& kv : node_) {
      const std::string k = kv.first.Scalar();
      if (!read_.count(k)) fail(k, "unknown key");
    }
  }

  std::string full(std::string_view key) const {
    return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
  }

 private:
  void mark(std::string_view key) { read_.insert(std::string(key)); }
  YAML::Node require(std::string_view key) {
    if (!has(key)) fail(key, "missing");
    mark(key);
    return node_[std::string(key)];
  }

  YAML::Node node_;
  Section section_;
  std::string file_;
  std::string prefix_;
  std::set<std::string> read_;
};

std::string resolve_dot_path(const std::string& s, const std::filesystem::path& dir) {
  if (s.rfind("./", 0) != 0) return s;
  return (dir / s.substr(2)).lexically_normal().string();
}

ProcessSpec parse_process(const YAML::Node& node, std::size_t index, const std::string& file,
                          const std::filesystem::path& dir,
                          const std::vector<std::pair<std::string, std::string>>& graph_env) {
  const std::string indexed = "processes[" + std::to_string(index) + "]";
  ProcessSpec p;
  {
    Reader first(node, file, indexed);
    p.name = first.string("name");
    static const std::regex kName("[A-Za-z0-9_][A-Za-z0-9_.-]*");
    if (!std::regex_match(p.name, kName)) {
      first.fail("name", "must be letters, digits, '_', '.' or '-', got '" + p.name + "'");
    }
    if (p.name == "launch") first.fail("name", "'launch' is reserved for the launcher's own messages");
  }
  Reader r(node, file, "processes[" + p.name + "]");
  r.string("name");
  p.command = r.strings("command", "must be a non-empty list of strings: the executable, then its arguments");
  for (auto& c : p.command) c = resolve_dot_path(c, dir);
  if (r.has("enabled")) p.enabled = r.boolean("enabled");
  p.env = graph_env;
  if (r.has("env")) {
    for (auto& [k, v] : r.string_map("env")) {
      const auto same = std::find_if(p.env.begin(), p.env.end(), [&](const auto& e) { return e.first == k; });
      if (same != p.env.end()) {
        same->second = v;
      } else {
        p.env.emplace_back(k, v);
      }
    }
  }
  if (r.has("required")) p.required = r.boolean("required");
  if (r.has("restart")) {
    const std::string s = r.choice("restart", {"never", "on-failure", "always"});
    p.restart = s == "never" ? Restart::kNever : s == "on-failure" ? Restart::kOnFailure : Restart::kAlways;
  }
  for (const char* key : {"max_restarts", "restart_delay_s"}) {
    if (r.has(key) && p.restart == Restart::kNever) {
      r.fail(key, "has no effect with restart: never (set restart: on-failure or always)");
    }
  }
  if (r.has("max_restarts")) p.max_restarts = r.count("max_restarts");
  if (r.has("restart_delay_s")) p.restart_delay_s = r.nonneg("restart_delay_s");
  if (r.has("start_after")) {
    Reader s = r.sub("start_after");
    StartAfter sa;
    sa.process = s.string("process");
    if (s.has("delay_s")) sa.delay_s = s.nonneg("delay_s");
    s.finish();
    p.start_after = sa;
  }
  if (r.has("ready_line")) {
    p.ready_line = r.string("ready_line");
    try {
      std::regex check(*p.ready_line);
    } catch (const std::regex_error& e) {
      r.fail("ready_line", std::string("not a valid regular expression: ") + e.what());
    }
  }
  r.finish();
  return p;
}

}  // namespace

const ProcessSpec* LaunchFile::find(std::string_view name) const {
  for (const auto& p : processes) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

int port_for(int base, int domain) { return base + kPortsPerDomain * domain; }

void apply_identity(LaunchFile& file, int domain, const std::filesystem::path& runs_dir) {
  if (domain < 0 || domain > kMaxDomain) throw std::invalid_argument("DDS domain " + std::to_string(domain) + " is outside 0..232");
  static const std::regex kSubstitution(R"(\$\(([a-z]+)([^)]*)\))");
  for (auto& p : file.processes) {
    for (std::size_t i = 0; i < p.command.size(); ++i) {
      const std::string key = file.file + ": key 'processes[" + p.name + "].command[" + std::to_string(i) + "]'";
      std::string& arg = p.command[i];
      std::string out;
      auto begin = arg.cbegin();
      for (std::sregex_iterator it(arg.cbegin(), arg.cend(), kSubstitution), end; it != end; ++it) {
        const std::smatch& m = *it;
        out.append(begin, m[0].first);
        const std::string what = m[1].str();
        const std::string rest = m[2].str();
        if (what == "domain" && rest.empty()) {
          out += std::to_string(domain);
        } else if (what == "runs" && rest.empty()) {
          out += runs_dir.string();
        } else if (what == "port" && std::regex_match(rest, std::regex(" +[0-9]{1,5}"))) {
          const int base = std::stoi(rest);
          const int port = port_for(base, domain);
          if (base < 1 || port > 65535) throw ParamError(key + ": $(port " + std::to_string(base) + ") is outside 1..65535 in domain " + std::to_string(domain));
          out += std::to_string(port);
        } else {
          throw ParamError(key + ": unknown substitution '" + m[0].str() + "' (known: $(domain), $(port N), $(runs))");
        }
        begin = m[0].second;
      }
      out.append(begin, arg.cend());
      arg = std::move(out);
    }
    p.env.emplace_back("POGO_DOMAIN", std::to_string(domain));
  }
}

ProcessSpec* LaunchFile::find(std::string_view name) {
  return const_cast<ProcessSpec*>(static_cast<const LaunchFile*>(this)->find(name));
}

namespace {

LaunchFile parse_root(const YAML::Node& node, const std::string& name, const std::filesystem::path& dir) {
  LaunchFile out;
  out.file = name;
  out.dir = std::filesystem::absolute(dir).lexically_normal();
  if (!node.IsMap()) throw ParamError(name + ": the file must be a mapping of keys to values");
  Reader root(node, name, "");
  out.graph = root.string("graph");
  if (root.has("grace_period_s")) out.grace_period_s = root.nonneg("grace_period_s");
  if (root.has("domain")) out.domain = root.integer_in_range("domain", 0, kMaxDomain);
  std::vector<std::pair<std::string, std::string>> env;
  if (root.has("env")) env = root.string_map("env");
  const YAML::Node list = root.raw("processes");
  if (!list.IsSequence() || list.size() == 0) root.fail("processes", "must be a non-empty list of processes");
  for (std::size_t i = 0; i < list.size(); ++i) {
    ProcessSpec p = parse_process(list[i], i, name, out.dir, env);
    if (out.find(p.name)) {
      throw ParamError(name + ": key 'processes[" + std::to_string(i) + "].name': '" + p.name +
                       "' is already the name of another process");
    }
    out.processes.push_back(std::move(p));
  }
  root.finish();

  for (const auto& p : out.processes) {
    if (!p.start_after) continue;
    const std::string key = "processes[" + p.name + "].start_after.process";
    const std::string& dep = p.start_after->process;
    if (dep == p.name) throw ParamError(name + ": key '" + key + "': a process cannot start after itself");
    if (!out.find(dep)) throw ParamError(name + ": key '" + key + "': no process named '" + dep + "'");
    // Each process waits for at most one other, so a cycle is a chain that comes back to p.
    // A cycle that does not pass through p is reported from one of its members.
    std::string chain = p.name;
    const ProcessSpec* q = out.find(dep);
    for (std::size_t steps = 0; q && steps < out.processes.size(); ++steps) {
      chain += " -> " + q->name;
      if (q->name == p.name) throw ParamError(name + ": key '" + key + "': start_after cycle " + chain);
      q = q->start_after ? out.find(q->start_after->process) : nullptr;
    }
  }
  return out;
}

}  // namespace

LaunchFile parse_launch_file(std::string_view yaml, const std::string& name, const std::filesystem::path& dir) {
  YAML::Node node;
  try {
    node = YAML::Load(std::string(yaml));
  } catch (const YAML::Exception& e) {
    throw ParamError(name + ": not valid YAML: " + e.what());
  }
  return parse_root(node, name, dir);
}

LaunchFile load_launch_file(const std::filesystem::path& path) {
  YAML::Node node;
  try {
    node = YAML::LoadFile(path.string());
  } catch (const YAML::BadFile&) {
    throw ParamError(path.string() + ": cannot open the launch file");
  } catch (const YAML::Exception& e) {
    throw ParamError(path.string() + ": not valid YAML: " + e.what());
  }
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  return parse_root(node, path.string(), dir);
}

void apply_set(LaunchFile& file, std::string_view assignment) {
  const std::string_view op = ".args+=";
  const auto at = assignment.find(op);
  if (at == std::string_view::npos || at == 0) {
    throw std::invalid_argument("--set '" + std::string(assignment) + "': must look like NAME.args+=VALUE");
  }
  const std::string name(assignment.substr(0, at));
  ProcessSpec* p = file.find(name);
  if (!p) throw std::invalid_argument("--set: no process named '" + name + "' in " + file.file);
  p->command.emplace_back(assignment.substr(at + op.size()));
}

std::string resolve_executable(const std::string& exe, const std::filesystem::path& first_dir) {
  if (exe.find('/') != std::string::npos) return exe;
  const auto usable = [](const std::filesystem::path& f) {
    std::error_code ec;
    return std::filesystem::is_regular_file(f, ec) && ::access(f.c_str(), X_OK) == 0;
  };
  if (!first_dir.empty() && usable(first_dir / exe)) return (first_dir / exe).string();
  const char* path = std::getenv("PATH");
  std::string_view rest = path ? path : "/usr/local/bin:/usr/bin:/bin";
  while (true) {
    const auto colon = rest.find(':');
    const std::string_view d = rest.substr(0, colon);
    const std::filesystem::path f = std::filesystem::path(d.empty() ? "." : std::string(d)) / exe;
    if (usable(f)) return f.string();
    if (colon == std::string_view::npos) break;
    rest.remove_prefix(colon + 1);
  }
  return {};
}

Graph select_graph(const LaunchFile& file, const std::vector<std::string>& only,
                   const std::vector<std::string>& skip, const std::filesystem::path& first_dir) {
  for (const auto* names : {&only, &skip}) {
    const char* option = names == &only ? "--only" : "--skip";
    for (const auto& n : *names) {
      const ProcessSpec* p = file.find(n);
      if (!p) throw std::invalid_argument(std::string(option) + ": no process named '" + n + "' in " + file.file);
      if (!p->enabled && names == &only) {
        throw std::invalid_argument(std::string(option) + ": process '" + n + "' is disabled (enabled: false) in " +
                                    file.file);
      }
    }
  }
  const auto listed = [](const std::vector<std::string>& v, const std::string& n) {
    return std::find(v.begin(), v.end(), n) != v.end();
  };
  Graph g;
  g.name = file.graph;
  g.file = file.file;
  g.grace_period_s = file.grace_period_s;
  for (const auto& p : file.processes) {
    const bool chosen = p.enabled && (only.empty() || listed(only, p.name)) && !listed(skip, p.name);
    if (!chosen) {
      g.not_started.push_back(p.name);
      continue;
    }
    ProcessSpec q = p;
    q.command[0] = resolve_executable(p.command[0], first_dir);
    if (q.command[0].empty()) {
      throw ParamError(file.file + ": key 'processes[" + p.name + "].command': executable '" + p.command[0] +
                       "' not found in " + (first_dir.empty() ? std::string() : first_dir.string() + " or ") +
                       "PATH");
    }
    g.processes.push_back(std::move(q));
  }
  if (g.processes.empty()) throw std::invalid_argument(file.file + ": no process left to start");
  return g;
}

}  // namespace pogo::launch
