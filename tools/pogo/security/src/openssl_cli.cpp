#include "pogo/security/openssl_cli.hpp"

#include "pogo/dds/security.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <random>
#include <stdexcept>

extern char** environ;

namespace pogo::security {

CommandResult run_command(const std::vector<std::string>& argv) {
  CommandResult result;
  int pipe_fds[2];
  if (pipe2(pipe_fds, O_CLOEXEC) != 0) return result;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int spawned = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipe_fds[1]);
  if (spawned != 0) {
    close(pipe_fds[0]);
    result.output = argv[0] + ": cannot be started (is the openssl package installed?)";
    return result;
  }
  std::array<char, 4096> buffer{};
  for (ssize_t n; (n = read(pipe_fds[0], buffer.data(), buffer.size())) != 0;) {
    if (n < 0) {
      if (errno == EINTR) continue;
      break;
    }
    result.output.append(buffer.data(), static_cast<std::size_t>(n));
  }
  close(pipe_fds[0]);
  int status = 0;
  pid_t waited = -1;
  while ((waited = waitpid(pid, &status, 0)) < 0 && errno == EINTR) {
  }
  result.exit_code = waited == pid && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::string run_checked(const std::vector<std::string>& argv, const std::string& what) {
  const CommandResult r = run_command(argv);
  if (r.exit_code != 0) throw std::runtime_error(what + " failed (" + argv.front() + (argv.size() > 1 ? " " + argv[1] : "") + "): " + r.output);
  return r.output;
}

namespace {

const std::vector<std::string> kNewKey{"-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-nodes"};

/// The subject dds::security_subject names (CN=NAME,O=PogoDrone), in openssl's -subj form.
std::string subject(const std::string& common_name) { return std::string("/O=") + dds::kSecurityOrganisation + "/CN=" + common_name; }

/// 128 random bits as hex: certificates issued again (renewed) never repeat a serial.
std::string random_serial() {
  std::random_device device;
  std::string hex = "0x";
  char byte[3];
  for (int i = 0; i < 16; ++i) {
    std::snprintf(byte, sizeof byte, "%02x", static_cast<unsigned>(device() & 0xFFu));
    hex += byte;
  }
  return hex;
}

void private_file(const fs::path& file) {
  fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write, fs::perm_options::replace);
}

std::vector<std::string> operator+(std::vector<std::string> head, const std::vector<std::string>& tail) {
  head.insert(head.end(), tail.begin(), tail.end());
  return head;
}

}  // namespace

void make_ca(const fs::path& key, const fs::path& cert, const std::string& common_name, int days) {
  run_checked(std::vector<std::string>{"openssl", "req", "-x509"} + kNewKey +
                  std::vector<std::string>{"-keyout", key.string(), "-out", cert.string(), "-days", std::to_string(days),
                                           "-subj", subject(common_name)},
              "making the CA " + common_name);
  private_file(key);
}

void issue_certificate(const fs::path& ca_cert, const fs::path& ca_key, const std::string& common_name, int days,
                       const fs::path& key, const fs::path& cert) {
  const fs::path request = cert.string() + ".csr";
  run_checked(std::vector<std::string>{"openssl", "req", "-new"} + kNewKey +
                  std::vector<std::string>{"-keyout", key.string(), "-out", request.string(), "-subj", subject(common_name)},
              "the key of " + common_name);
  private_file(key);
  run_checked({"openssl", "x509", "-req", "-in", request.string(), "-CA", ca_cert.string(), "-CAkey", ca_key.string(),
               "-set_serial", random_serial(), "-days",
               std::to_string(days), "-sha256", "-out", cert.string()},
              "the certificate of " + common_name);
  fs::remove(request);
}

void sign_document(const fs::path& ca_cert, const fs::path& ca_key, const fs::path& document, const fs::path& signed_out) {
  run_checked({"openssl", "smime", "-sign", "-text", "-in", document.string(), "-out", signed_out.string(), "-signer",
               ca_cert.string(), "-inkey", ca_key.string()},
              "signing " + document.filename().string());
}

std::string certificate_end(const fs::path& cert) {
  const std::string out = run_checked({"openssl", "x509", "-noout", "-enddate", "-in", cert.string()}, "reading " + cert.string());
  const auto at = out.find("notAfter=");
  if (at == std::string::npos) throw std::runtime_error("reading " + cert.string() + ": no notAfter in: " + out);
  const auto from = at + 9;
  return out.substr(from, out.find('\n', from) - from);
}

}  // namespace pogo::security
