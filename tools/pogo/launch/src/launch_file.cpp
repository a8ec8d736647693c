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

constexpr int kMaxRestarts = 1'000'000;

/// An env mapping: names that are valid environment variable names, each to one value.
std::vector<std::pair<std::string, std::string>> env_map(Section& s, std::string_view key) {
  static const std::regex kName("[A-Za-z_][A-Za-z0-9_]*");
  auto out = s.scalar_map(key);
  for (const auto& kv : out) {
    if (!std::regex_match(kv.first, kName)) s.fail(std::string(key) + "." + kv.first, "not a valid environment variable name");
  }
  return out;
}

std::string resolve_dot_path(const std::string& s, const std::filesystem::path& dir) {
  if (s.rfind("./", 0) != 0) return s;
  return (dir / s.substr(2)).lexically_normal().string();
}

// `item` is the list item processes[index]; once its name is known, errors name it by that.
ProcessSpec parse_process(const Section& item, const std::filesystem::path& dir,
                          const std::vector<std::pair<std::string, std::string>>& graph_env) {
  ProcessSpec p;
  {
    Section first = item;
    p.name = first.word("name");
    static const std::regex kName("[A-Za-z0-9_][A-Za-z0-9_.-]*");
    if (!std::regex_match(p.name, kName)) {
      first.fail("name", "must be letters, digits, '_', '.' or '-', got '" + p.name + "'");
    }
    if (p.name == "launch") first.fail("name", "'launch' is reserved for the launcher's own messages");
  }
  Section r = item.renamed("processes[" + p.name + "]");
  p.command = r.nonempty_words("command", "must be a non-empty list of strings: the executable, then its arguments");
  for (auto& c : p.command) c = resolve_dot_path(c, dir);
  if (r.has("host")) p.host = r.word("host");
  if (r.has("enabled")) p.enabled = r.boolean("enabled");
  p.env = graph_env;
  if (r.has("env")) {
    for (auto& [k, v] : env_map(r, "env")) {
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
  if (r.has("max_restarts")) p.max_restarts = r.integer_in_range("max_restarts", 0, kMaxRestarts);
  if (r.has("restart_delay_s")) p.restart_delay_s = r.nonneg("restart_delay_s");
  if (r.has("start_after")) {
    Section s = r.section("start_after");
    StartAfter sa;
    sa.process = s.word("process");
    if (s.has("delay_s")) sa.delay_s = s.nonneg("delay_s");
    s.finish();
    p.start_after = sa;
  }
  if (r.has("ready_line")) {
    p.ready_line = r.word("ready_line");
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

const Host* LaunchFile::host(std::string_view name) const {
  for (const auto& h : hosts) {
    if (h.name == name) return &h;
  }
  return nullptr;
}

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
        } else if (what == "address" && std::regex_match(rest, std::regex(" +[A-Za-z0-9_][A-Za-z0-9_.-]*"))) {
          const Host* h = file.host(rest.substr(rest.find_first_not_of(' ')));
          if (h == nullptr) throw ParamError(key + ": '" + m[0].str() + "' names no host of the file's hosts:");
          out += h->address;
        } else if (what == "port" && std::regex_match(rest, std::regex(" +[0-9]{1,5}"))) {
          const int base = std::stoi(rest);
          const int port = port_for(base, domain);
          if (base < 1 || port > 65535) throw ParamError(key + ": $(port " + std::to_string(base) + ") is outside 1..65535 in domain " + std::to_string(domain));
          out += std::to_string(port);
        } else {
          throw ParamError(key + ": unknown substitution '" + m[0].str() + "' (known: $(domain), $(port N), $(runs), $(address HOST))");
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

std::vector<Host> parse_hosts(Section& root) {
  static const std::regex kName("[A-Za-z0-9_][A-Za-z0-9_.-]*");
  static const std::regex kAddress(R"((25[0-5]|2[0-4][0-9]|1?[0-9]?[0-9])(\.(25[0-5]|2[0-4][0-9]|1?[0-9]?[0-9])){3})");
  std::vector<Host> out;
  Section hosts = root.section("hosts");
  for (const std::string& name : hosts.keys()) {
    if (!std::regex_match(name, kName)) hosts.fail(name, "a host name must be letters, digits, '_', '.' or '-'");
    Section h = hosts.section(name);
    Host host{name, h.word("address")};
    if (!std::regex_match(host.address, kAddress)) h.fail("address", "must be an IPv4 address, got '" + host.address + "'");
    for (const auto& other : out) {
      if (other.address == host.address) h.fail("address", host.address + " is already the address of host " + other.name);
    }
    h.finish();
    out.push_back(std::move(host));
  }
  if (out.empty()) root.fail("hosts", "must name at least one host");
  hosts.finish();
  return out;
}

Discovery parse_discovery(Section d, const LaunchFile& file) {
  Discovery out;
  if (d.has("peers")) {
    if (!d.boolean("peers")) d.fail("peers", "only peers: true (or servers: [...] instead)");
    if (d.has("servers") || d.has("port")) d.fail("peers", "peers: true takes no servers or port");
    out.peers = true;
    d.finish();
    return out;
  }
  out.servers = d.nonempty_words("servers", "must be a non-empty list of host names (or peers: true)");
  if (out.servers.size() > 4) d.fail("servers", "at most 4 discovery servers");
  for (std::size_t i = 0; i < out.servers.size(); ++i) {
    if (!file.host(out.servers[i])) d.fail("servers", "no host named '" + out.servers[i] + "' in hosts:");
    for (std::size_t j = 0; j < i; ++j) {
      if (out.servers[j] == out.servers[i]) d.fail("servers", "host '" + out.servers[i] + "' is named twice");
    }
  }
  if (d.has("port")) out.port = d.integer_in_range("port", 1, 65535);
  d.finish();
  return out;
}

LaunchFile parse_root(const YAML::Node& node, const std::string& name, const std::filesystem::path& dir) {
  LaunchFile out;
  out.file = name;
  out.dir = std::filesystem::absolute(dir).lexically_normal();
  if (!node.IsMap()) throw ParamError(name + ": the file must be a mapping of keys to values");
  Section root(node, name, "");
  out.graph = root.word("graph");
  if (root.has("grace_period_s")) out.grace_period_s = root.nonneg("grace_period_s");
  if (root.has("domain")) out.domain = root.integer_in_range("domain", 0, kMaxDomain);
  std::vector<std::pair<std::string, std::string>> env;
  if (root.has("env")) env = env_map(root, "env");
  if (root.has("hosts")) out.hosts = parse_hosts(root);
  if (root.has("discovery")) {
    if (out.hosts.empty()) root.fail("discovery", "only with hosts: (a graph on one host discovers over loopback)");
    out.discovery = parse_discovery(root.section("discovery"), out);
  } else if (!out.hosts.empty()) {
    root.fail("discovery", "missing: a graph with hosts: needs its discovery servers");
  }
  const std::vector<Section> items = root.sections("processes");
  for (std::size_t i = 0; i < items.size(); ++i) {
    ProcessSpec p = parse_process(items[i], out.dir, env);
    if (out.find(p.name)) {
      throw ParamError(name + ": key 'processes[" + std::to_string(i) + "].name': '" + p.name +
                       "' is already the name of another process");
    }
    if (!out.hosts.empty() && p.host.empty()) {
      throw ParamError(name + ": key 'processes[" + p.name + "].host': missing: with hosts: every process names its host");
    }
    if (!p.host.empty() && !out.host(p.host)) {
      throw ParamError(name + ": key 'processes[" + p.name + "].host': " +
                       (out.hosts.empty() ? "only with hosts:" : "no host named '" + p.host + "' in hosts:"));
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

namespace {

constexpr int kMaxIncludeDepth = 8;

YAML::Node load_yaml(const std::filesystem::path& path) { return config::ParamFile::load(path, "launch file").node(); }

std::filesystem::path folder_of(const std::filesystem::path& path) {
  return path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
}

/// "./" command elements of an included file resolved against its own folder, before the including file's
/// keys (resolved against theirs) go over them.
void resolve_commands(YAML::Node& processes, const std::filesystem::path& dir) {
  for (YAML::Node p : processes) {
    YAML::Node command = p["command"];
    for (std::size_t i = 0; i < command.size(); ++i) {
      command[i] = resolve_dot_path(command[i].Scalar(), std::filesystem::absolute(dir));
    }
  }
}

std::string name_of(const YAML::Node& process) {
  const YAML::Node n = process.IsMap() ? process["name"] : YAML::Node();
  return n.IsDefined() && n.IsScalar() ? n.Scalar() : std::string();
}

/// `over`'s keys (a launch file with include:) over `base` (the included graph, already valid on its own). Keys
/// `over` does not know are an error here; the values are checked when the merged graph is parsed.
YAML::Node merged(YAML::Node base, const YAML::Node& over, const std::string& name, const std::string& included) {
  Section keys(over, name, "");
  (void)keys.word("include");
  if (keys.has("graph")) base["graph"] = keys.word("graph");
  if (keys.has("grace_period_s")) base["grace_period_s"] = keys.nonneg("grace_period_s");
  if (keys.has("domain")) base["domain"] = keys.integer_in_range("domain", 0, kMaxDomain);
  for (const char* whole : {"hosts", "discovery"}) {  // replaced whole; checked when the merged graph is parsed
    if (keys.has(whole)) {
      (void)keys.section(whole);
      base[whole] = YAML::Clone(over[whole]);
    }
  }
  if (keys.has("env")) {
    if (!base["env"]) base["env"] = YAML::Node(YAML::NodeType::Map);
    for (const auto& [k, v] : keys.scalar_map("env")) base["env"][k] = v;
  }
  YAML::Node processes = base["processes"];
  if (keys.has("remove")) {
    for (const std::string& gone : keys.nonempty_words("remove", "must be a non-empty list of process names")) {
      YAML::Node kept(YAML::NodeType::Sequence);
      bool found = false;
      for (const YAML::Node& p : processes) {
        if (name_of(p) == gone) {
          found = true;
        } else {
          kept.push_back(p);
        }
      }
      if (!found) keys.fail("remove", "no process named '" + gone + "' in " + included);
      processes = kept;
    }
  }
  if (keys.has("processes")) {
    const std::vector<Section> entries = keys.sections("processes");
    for (std::size_t i = 0; i < entries.size(); ++i) {
      Section entry = entries[i];
      const std::string who = entry.word("name");
      const YAML::Node given = over["processes"][i];
      bool replaced = false;
      for (YAML::Node p : processes) {  // handles: assignments change the list's own entries
        if (name_of(p) != who) continue;
        for (const auto& kv : given) p[kv.first.Scalar()] = YAML::Clone(kv.second);
        replaced = true;
      }
      if (!replaced) processes.push_back(YAML::Clone(given));
    }
  }
  keys.finish();
  base["processes"] = processes;
  return base;
}

/// A launch description (file `name`, "./" paths against `dir`) with its include resolved, recursively.
YAML::Node resolved(YAML::Node node, const std::string& name, const std::filesystem::path& dir, int depth) {
  if (!node.IsMap() || !node["include"]) return node;
  Section top(node, name, "");
  const std::filesystem::path included = dir / top.word("include");
  if (depth >= kMaxIncludeDepth) top.fail("include", "more than 8 nested includes (does a file include itself?)");
  const std::filesystem::path included_dir = folder_of(included);
  YAML::Node base = YAML::Clone(resolved(load_yaml(included), included.string(), included_dir, depth + 1));
  (void)parse_root(base, included.string(), included_dir);  // valid on its own, its errors naming it
  YAML::Node processes = base["processes"];
  resolve_commands(processes, included_dir);
  return merged(base, node, name, included.string());
}

}  // namespace

LaunchFile parse_launch_file(std::string_view yaml, const std::string& name, const std::filesystem::path& dir) {
  YAML::Node node;
  try {
    node = YAML::Load(std::string(yaml));
  } catch (const YAML::Exception& e) {
    throw ParamError(name + ": not valid YAML: " + e.what());
  }
  return parse_root(resolved(node, name, dir, 0), name, dir);
}

LaunchFile load_launch_file(const std::filesystem::path& path) {
  return parse_root(resolved(load_yaml(path), path.string(), folder_of(path), 0), path.string(), folder_of(path));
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

Graph select_graph(const LaunchFile& file, const std::vector<std::string>& only, const std::vector<std::string>& skip,
                   const std::filesystem::path& first_dir, const std::string& host) {
  if (!host.empty() && file.hosts.empty()) throw std::invalid_argument("--host " + host + ": " + file.file + " has no hosts:");
  if (host.empty() && !file.hosts.empty()) {
    throw std::invalid_argument(file.file + " spreads the graph over hosts: start each with --host NAME");
  }
  if (!host.empty() && !file.host(host)) throw std::invalid_argument("--host: no host named '" + host + "' in " + file.file);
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
  std::string running;
  for (const auto& p : file.processes) {
    const bool chosen = p.enabled && (only.empty() || listed(only, p.name)) && !listed(skip, p.name);
    if (chosen) running += (running.empty() ? "" : " ") + p.name;
    if (chosen && p.host != host) continue;  // another host's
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
  if (g.processes.empty()) {
    throw std::invalid_argument(file.file + ": no process left to start" + (host.empty() ? "" : " on host " + host));
  }
  // What runs, for processes whose work depends on who else is in the graph (the mocap bridge waits for its
  // readers): the names, space-separated, on every host.
  for (auto& p : g.processes) {
    p.env.emplace_back(std::string(kGraphProcessesVariable), running);
    p.env.emplace_back(std::string(kProcessNameVariable), p.name);
  }
  return g;
}

}  // namespace pogo::launch
