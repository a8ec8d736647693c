#pragma once
// The two documents of the DDS Security builtin access control (OMG DDS Security 1.1, 9.4.1.2 and 9.4.1.3), as XML
// before signing: the domain's governance (what is protected and how) and one identity's permissions. Pure text:
// `pogo security init` signs them (openssl smime) and the participants' middleware reads them.

#include <string>

#include "pogo/security/roles.hpp"

namespace pogo::security {

/// Domains 0..232 (every domain a graph can use, POGO_DOMAIN), unauthenticated participants refused, join access
/// control on; discovery, liveliness and every RTPS message encrypted; every topic (pogo/* and any other) with
/// discovery and liveliness protection, read and write access control, and its metadata and data encrypted
/// (AES-GCM). Nothing of the graph is sent in clear.
std::string governance_xml();

/// A validity window in the documents' form, UTC: "YYYY-MM-DDTHH:MM:SS".
struct Validity {
  std::string not_before, not_after;
};

/// `seconds_since_epoch` (UTC) in the documents' form. Throws std::invalid_argument outside years 1970..9999.
std::string document_time(long long seconds_since_epoch);

/// The permissions of `role`, granted to `subject` (pogo/dds/security.hpp security_subject) within `validity`, on
/// domains 0..232: its deny rule first (the first matching rule decides), then its allow rule; anything else denied.
std::string permissions_xml(const Role& role, const std::string& subject, const Validity& validity);

}  // namespace pogo::security
