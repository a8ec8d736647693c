#pragma once
// DDS Security for a participant: the builtin plugins of Fast DDS (PKI-DH authentication, Access-Permissions access
// control, AES-GCM-GMAC cryptography) turned on by the participant's properties, from a security folder that
// `pogo security init DIR` makes. The folder's layout is defined here, once, for the tool that writes it and the
// participants that read it. The plugins and their documents are the deployment's choice, not a QoS one: the folder
// holds the governance (what is protected) and each identity's permissions (what it may do), both signed.
//
//   DIR/ca/identity_ca.pem        the CA that signs every identity certificate
//   DIR/ca/permissions_ca.pem     the CA that signs the governance and every permissions document
//   DIR/governance.p7s            the domain's governance (S/MIME, signed by the permissions CA)
//   DIR/identities/NAME/cert.pem  NAME's certificate (subject CN=NAME, O=PogoDrone)
//   DIR/identities/NAME/key.pem   its private key
//   DIR/identities/NAME/permissions.p7s  what NAME may publish and subscribe (S/MIME, signed)

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace pogo::dds {

/// The organisation in every identity's subject, and the subject of identity `name` as a permissions document
/// names it (RFC 2253 order; Fast DDS compares subject names attribute by attribute).
inline constexpr const char* kSecurityOrganisation = "PogoDrone";
std::string security_subject(const std::string& identity);

/// The files of one identity in a security folder.
struct SecurityFiles {
  std::filesystem::path identity_ca, permissions_ca, governance, certificate, private_key, permissions;
};
SecurityFiles security_files(const std::filesystem::path& dir, const std::string& identity);

/// The folder a participant secures itself with: `requested` when not empty, else $POGO_SECURE, else none (an empty
/// string: security off).
std::string resolve_security_dir(const std::string& requested);

/// The identity a tool's participant uses: $POGO_IDENTITY when set (`pogo --identity NAME`), else `tool_default`.
std::string resolve_tool_identity(const std::string& tool_default);

/// Whether `identity` is a name a security folder can hold: 1 to 64 of [a-z0-9-], starting with a letter.
bool valid_identity_name(const std::string& identity);

/// The participant properties that turn the builtin plugins on for `identity` of `dir`. Throws std::invalid_argument
/// naming the identity, the folder and the file when the name is not valid or a file is missing or unreadable (a
/// missing identity otherwise shows only as the middleware's refusal to create the participant).
std::vector<std::pair<std::string, std::string>> security_properties(const std::filesystem::path& dir, const std::string& identity);

/// Why `cert` is not a valid certificate of `ca` at this instant ("certificate has expired", ...), or "" when it is.
std::string certificate_problem(const std::filesystem::path& ca, const std::filesystem::path& cert);

/// Why `signed_doc` (S/MIME) does not verify against `ca` (edited after signing, another CA's), or "" when it does.
std::string signature_problem(const std::filesystem::path& ca, const std::filesystem::path& signed_doc);

/// Why the permissions document (its text) is not the one for `identity` at `now_utc` ("YYYY-MM-DDTHH:MM:SS"): its grant
/// names another subject, or the instant is outside its validity; "" when it is.
std::string permissions_problem(const std::filesystem::path& permissions, const std::string& identity, const std::string& now_utc);

/// The first reason the builtin plugins will refuse `identity` of `dir`, naming the file ("" when none is found): its
/// certificate, the governance, its permissions (signature, subject, validity now), checked as the plugins check them.
std::string security_problem(const std::filesystem::path& dir, const std::string& identity);

/// Whether the permissions `identity` holds in `dir` grant publishing (or subscribing to) `topic`, read from its signed
/// document as the builtin access control reads it: the first rule whose topics match decides, deny rules included;
/// no match: denied. For the errors of a refused endpoint, which the middleware does not explain to its caller.
bool security_grants(const std::filesystem::path& dir, const std::string& identity, const std::string& topic, bool publish);

}  // namespace pogo::dds
