// Why the builtin plugins will refuse an identity, found as they find it (OpenSSL's verification of the certificate
// chain at this instant, and of the S/MIME signatures): their own log says little ("Error" and an empty message for an
// expired certificate), so a refused participant names the file and the reason itself.
#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

#include <ctime>
#include <memory>

#include "pogo/dds/security.hpp"

namespace pogo::dds {

namespace fs = std::filesystem;

namespace {

template <class T, void (*Free)(T*)>
struct Deleter {
  void operator()(T* p) const { Free(p); }
};
using Bio = std::unique_ptr<BIO, Deleter<BIO, BIO_free_all>>;
using Cert = std::unique_ptr<X509, Deleter<X509, X509_free>>;
using Store = std::unique_ptr<X509_STORE, Deleter<X509_STORE, X509_STORE_free>>;
using StoreCtx = std::unique_ptr<X509_STORE_CTX, Deleter<X509_STORE_CTX, X509_STORE_CTX_free>>;
using Pkcs7 = std::unique_ptr<PKCS7, Deleter<PKCS7, PKCS7_free>>;
void free_stack(STACK_OF(X509) * s) { sk_X509_free(s); }  // the stack only: its certificates are owned elsewhere
using CertStack = std::unique_ptr<STACK_OF(X509), Deleter<STACK_OF(X509), free_stack>>;

Cert read_cert(const fs::path& file) {
  const Bio bio(BIO_new_file(file.c_str(), "r"));
  return Cert(bio ? PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr) : nullptr);
}

/// A store that trusts only `ca`, or null when it cannot be read.
Store store_of(const Cert& ca_cert) {
  if (!ca_cert) return nullptr;
  Store store(X509_STORE_new());
  if (!store || X509_STORE_add_cert(store.get(), ca_cert.get()) != 1) return nullptr;
  return store;
}

/// The reason of the last error OpenSSL queued, the queue cleared.
std::string openssl_reason() {
  const unsigned long e = ERR_peek_last_error();
  ERR_clear_error();
  const char* reason = e == 0 ? nullptr : ERR_reason_error_string(e);
  return reason == nullptr ? "unknown" : reason;
}

}  // namespace

std::string certificate_problem(const fs::path& ca, const fs::path& cert) {
  ERR_clear_error();  // what an earlier failure (the middleware's own, in this thread) left
  const Cert ca_cert = read_cert(ca);
  const Store store = store_of(ca_cert);
  if (!store) return "the CA certificate " + ca.string() + " cannot be read";
  const Cert c = read_cert(cert);
  if (!c) return "not a PEM certificate";
  const StoreCtx ctx(X509_STORE_CTX_new());
  if (!ctx || X509_STORE_CTX_init(ctx.get(), store.get(), c.get(), nullptr) != 1) return "cannot be verified (out of memory)";
  if (X509_verify_cert(ctx.get()) == 1) return "";
  return X509_verify_cert_error_string(X509_STORE_CTX_get_error(ctx.get()));
}

std::string signature_problem(const fs::path& ca, const fs::path& signed_doc) {
  ERR_clear_error();
  const Cert ca_cert = read_cert(ca);
  const Store store = store_of(ca_cert);
  if (!store) return "the CA certificate " + ca.string() + " cannot be read";
  const Bio in(BIO_new_file(signed_doc.c_str(), "r"));
  if (!in) return "cannot be read";
  BIO* content_raw = nullptr;
  const Pkcs7 p7(SMIME_read_PKCS7(in.get(), &content_raw));
  const Bio content(content_raw);
  if (!p7) {
    ERR_clear_error();
    return "not an S/MIME signed document";
  }
  // The signer must be the CA itself, not any certificate the document carries that chains to it (NOINTERN: only the
  // certificates given; NOVERIFY: the CA needs no chain of its own).
  const CertStack signers(sk_X509_new_null());
  if (!signers || sk_X509_push(signers.get(), ca_cert.get()) == 0) return "cannot be verified (out of memory)";
  const Bio out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), signers.get(), store.get(), content.get(), out.get(), PKCS7_TEXT | PKCS7_NOINTERN | PKCS7_NOVERIFY) == 1) {
    return "";
  }
  const std::string reason = openssl_reason();
  if (reason == "digest failure" || reason == "signature failure") return "its signature does not match its content (edited after signing)";
  if (reason == "signer certificate not found" || reason == "certificate verify error") return "not signed by this folder's permissions CA";
  return "its signature does not verify (" + reason + ")";
}

std::string security_problem(const fs::path& dir, const std::string& identity) {
  const SecurityFiles f = security_files(dir, identity);
  if (auto p = certificate_problem(f.identity_ca, f.certificate); !p.empty()) return "the certificate " + f.certificate.string() + ": " + p;
  if (auto p = signature_problem(f.permissions_ca, f.governance); !p.empty()) return "the governance " + f.governance.string() + ": " + p;
  if (auto p = signature_problem(f.permissions_ca, f.permissions); !p.empty()) return "the permissions " + f.permissions.string() + ": " + p;
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char now_text[32];
  std::strftime(now_text, sizeof now_text, "%Y-%m-%dT%H:%M:%S", &utc);
  if (auto p = permissions_problem(f.permissions, identity, now_text); !p.empty()) return "the permissions " + f.permissions.string() + ": " + p;
  return "";
}

}  // namespace pogo::dds
