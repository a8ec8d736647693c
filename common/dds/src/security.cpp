#include "pogo/dds/security.hpp"

#include <fnmatch.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace pogo::dds {

namespace fs = std::filesystem;

std::string security_subject(const std::string& identity) {
  return "CN=" + identity + ",O=" + kSecurityOrganisation;
}

SecurityFiles security_files(const fs::path& dir, const std::string& identity) {
  const fs::path id = dir / "identities" / identity;
  return {dir / "ca" / "identity_ca.pem", dir / "ca" / "permissions_ca.pem", dir / "governance.p7s",
          id / "cert.pem",                id / "key.pem",                     id / "permissions.p7s"};
}

std::string resolve_security_dir(const std::string& requested) {
  if (!requested.empty()) return requested;
  const char* env = std::getenv("POGO_SECURE");
  return env == nullptr ? std::string() : std::string(env);
}

std::string resolve_tool_identity(const std::string& tool_default) {
  const char* env = std::getenv("POGO_IDENTITY");
  return env == nullptr || *env == '\0' ? tool_default : std::string(env);
}

bool valid_identity_name(const std::string& identity) {
  if (identity.empty() || identity.size() > 64 || identity[0] < 'a' || identity[0] > 'z') return false;
  return identity.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789-") == std::string::npos;
}

namespace {

void require_readable(const fs::path& file, const std::string& what, const std::string& identity, const fs::path& dir) {
  std::ifstream in(file);
  if (in) return;
  throw std::invalid_argument("DDS Security: identity '" + identity + "' of " + dir.string() + ": " + what + " " +
                              file.string() + (fs::exists(file) ? " cannot be read" : " does not exist") +
                              " (pogo security init " + dir.string() + " makes the folder; `pogo security check` verifies it)");
}

std::string uri(const fs::path& file) { return "file://" + fs::absolute(file).string(); }

}  // namespace

std::vector<std::pair<std::string, std::string>> security_properties(const fs::path& dir, const std::string& identity) {
  if (!valid_identity_name(identity)) {
    throw std::invalid_argument("DDS Security: '" + identity + "' is not an identity name (1 to 64 of a-z, 0-9 and -, a letter first)");
  }
  const SecurityFiles f = security_files(dir, identity);
  require_readable(f.identity_ca, "the identity CA", identity, dir);
  require_readable(f.permissions_ca, "the permissions CA", identity, dir);
  require_readable(f.governance, "the governance", identity, dir);
  require_readable(f.certificate, "the certificate", identity, dir);
  require_readable(f.private_key, "the private key", identity, dir);
  require_readable(f.permissions, "the permissions", identity, dir);
  return {
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {"dds.sec.auth.builtin.PKI-DH.identity_ca", uri(f.identity_ca)},
      {"dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(f.certificate)},
      {"dds.sec.auth.builtin.PKI-DH.private_key", uri(f.private_key)},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {"dds.sec.access.builtin.Access-Permissions.permissions_ca", uri(f.permissions_ca)},
      {"dds.sec.access.builtin.Access-Permissions.governance", uri(f.governance)},
      {"dds.sec.access.builtin.Access-Permissions.permissions", uri(f.permissions)},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
  };
}

namespace {

/// The text of every <tag>...</tag> in `text`, in order.
std::vector<std::string> elements(const std::string& text, const std::string& tag) {
  std::vector<std::string> out;
  const std::string open = "<" + tag + ">", close = "</" + tag + ">";
  for (auto at = text.find(open); at != std::string::npos; at = text.find(open, at)) {
    const auto end = text.find(close, at);
    if (end == std::string::npos) break;
    out.push_back(text.substr(at + open.size(), end - at - open.size()));
    at = end;
  }
  return out;
}

/// The text of the first <tag>...</tag> in `text`, or "".
std::string first(const std::string& text, const std::string& tag) {
  const auto all = elements(text, tag);
  return all.empty() ? std::string() : all.front();
}

}  // namespace

std::string permissions_problem(const fs::path& permissions, const std::string& identity, const std::string& now_utc) {
  std::ifstream in(permissions);
  const std::string text{std::istreambuf_iterator<char>(in), {}};
  if (first(text, "subject_name") != security_subject(identity)) {
    return "its grant is for '" + first(text, "subject_name") + "', not " + security_subject(identity);
  }
  const std::string from = first(text, "not_before"), to = first(text, "not_after");
  // The documents' form sorts as text; pogo security init writes UTC with a day to spare on each side, as Fast DDS reads
  // the times in the host's time zone.
  if (from.empty() || to.empty()) return "it has no validity";
  if (now_utc < from || now_utc > to) return "valid from " + from + " to " + to + " (UTC), not now (" + now_utc + ")";
  return "";
}

bool security_grants(const fs::path& dir, const std::string& identity, const std::string& topic, bool publish) {
  std::ifstream in(security_files(dir, identity).permissions);
  const std::string text{std::istreambuf_iterator<char>(in), {}};
  // Rules in document order: each <allow_rule> or <deny_rule>, with its publish or subscribe topics.
  for (auto at = text.find("_rule>"); at != std::string::npos; at = text.find("_rule>", at + 1)) {
    const bool allow = at >= 6 && text.compare(at - 6, 6, "<allow") == 0;
    const bool deny = at >= 5 && text.compare(at - 5, 5, "<deny") == 0;
    if (!allow && !deny) continue;
    const auto end = text.find(allow ? "</allow_rule>" : "</deny_rule>", at);
    const std::string rule = text.substr(at, end == std::string::npos ? std::string::npos : end - at);
    for (const auto& block : elements(rule, publish ? "publish" : "subscribe")) {
      for (const auto& pattern : elements(block, "topic")) {
        if (fnmatch(pattern.c_str(), topic.c_str(), 0) == 0) return allow;
      }
    }
  }
  return false;
}

}  // namespace pogo::dds
