#include "pogo/config/graph_identity.hpp"

#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <random>
#include <stdexcept>

namespace pogo::config {
namespace {

constexpr std::size_t kMaxIdLength = 80;

bool safe(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-';
}

std::uint64_t netns_inode() {
  struct stat st {};
  if (::stat("/proc/self/ns/net", &st) != 0) return 0;
  return static_cast<std::uint64_t>(st.st_ino);
}

}  // namespace

std::string GraphIdentity::key() const {
  std::string k = "domain-" + std::to_string(domain) + "-netns-" + std::to_string(netns);
  if (!graph_id.empty()) k += "-graph-" + graph_id;
  return k;
}

std::string GraphIdentity::describe() const {
  return "domain " + std::to_string(domain) + ", " + (graph_id.empty() ? std::string("no graph id (not started by pogo launch)")
                                                                        : "graph " + graph_id) +
         ", network namespace " + std::to_string(netns);
}

void validate_graph_id(std::string_view id) {
  if (id.empty() || id.size() > kMaxIdLength) {
    throw std::invalid_argument("POGO_GRAPH_ID must be 1-" + std::to_string(kMaxIdLength) + " characters, not " + std::to_string(id.size()));
  }
  for (const char c : id) {
    if (!safe(c)) throw std::invalid_argument("POGO_GRAPH_ID '" + std::string(id) + "' has a character outside A-Z a-z 0-9 . _ -");
  }
}

GraphIdentity this_graph(int domain) {
  GraphIdentity g;
  g.domain = domain;
  if (const char* env = std::getenv("POGO_GRAPH_ID"); env != nullptr && *env != '\0') {
    validate_graph_id(env);
    g.graph_id = env;
  }
  g.netns = netns_inode();
  return g;
}

std::string new_graph_id(std::string_view graph) {
  std::string name;
  for (const char c : graph.substr(0, kMaxIdLength - 17)) name += safe(c) ? c : '_';
  if (name.empty()) name = "graph";
  std::random_device rd;
  const std::uint64_t bits = (static_cast<std::uint64_t>(rd()) << 32) ^ rd();
  char hex[20];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(bits));
  return name + "-" + hex;
}

}  // namespace pogo::config
