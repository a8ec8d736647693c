#pragma once
// The certificate work of `pogo security`, done by the openssl command line (Debian's openssl package), never by
// hand-written crypto: elliptic-curve keys (P-256, which the builtin PKI-DH plugin verifies as ECDSA-SHA256),
// self-signed CAs, identity certificates, S/MIME signatures of the governance and permissions (their checks are
// pogo/dds/security.hpp's, which a refused participant makes too).

#include <filesystem>
#include <string>
#include <vector>

namespace pogo::security {

/// What a command printed and how it ended.
struct CommandResult {
  int exit_code = -1;  ///< -1: it could not be started or was killed
  std::string output;  ///< stdout and stderr together
};

/// Runs `argv` (argv[0] looked up on PATH), its output captured. Never throws for the command's failure.
CommandResult run_command(const std::vector<std::string>& argv);

/// As run_command, throwing std::runtime_error with the command's output when it does not exit 0.
std::string run_checked(const std::vector<std::string>& argv, const std::string& what);

namespace fs = std::filesystem;

/// A self-signed CA valid `days` from now: its key (mode 0600) and certificate.
void make_ca(const fs::path& key, const fs::path& cert, const std::string& common_name, int days);

/// A key (mode 0600) and a certificate for `common_name`, signed by the CA, valid `days` from now.
void issue_certificate(const fs::path& ca_cert, const fs::path& ca_key, const std::string& common_name, int days,
                       const fs::path& key, const fs::path& cert);

/// `document` signed by the CA as S/MIME with the document in clear (what the builtin access control reads).
void sign_document(const fs::path& ca_cert, const fs::path& ca_key, const fs::path& document, const fs::path& signed_out);

/// The certificate's last valid instant as openssl prints it ("Dec 21 18:00:00 2027 GMT").
std::string certificate_end(const fs::path& cert);

}  // namespace pogo::security
