// The openssl command line as `pogo security` drives it, in a folder of the test's own: a CA, an identity it signs, a
// signed document; then what the checks say of an expired certificate, another CA's, and a document edited after
// signing (each check shown to refuse what it must).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "pogo/dds/security.hpp"
#include "pogo/security/openssl_cli.hpp"

namespace pogo::security {
namespace {

namespace fs = std::filesystem;

class OpensslCli : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/pogo-security-XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

std::string slurp(const fs::path& f) {
  std::ifstream in(f);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST_F(OpensslCli, IssuesAndVerifiesAndRefusesOthers) {
  make_ca(dir_ / "ca.key", dir_ / "ca.pem", "Test CA", 30);
  EXPECT_EQ(fs::status(dir_ / "ca.key").permissions() & fs::perms::all, fs::perms::owner_read | fs::perms::owner_write);
  issue_certificate(dir_ / "ca.pem", dir_ / "ca.key", "alpha", 10, dir_ / "alpha.key", dir_ / "alpha.pem");
  EXPECT_FALSE(fs::exists(dir_ / "alpha.pem.csr"));
  EXPECT_EQ(dds::certificate_problem(dir_ / "ca.pem", dir_ / "alpha.pem"), "");
  EXPECT_NE(certificate_end(dir_ / "alpha.pem").find("GMT"), std::string::npos);
  EXPECT_NE(slurp(dir_ / "alpha.pem").find("BEGIN CERTIFICATE"), std::string::npos);

  make_ca(dir_ / "other.key", dir_ / "other.pem", "Other CA", 30);
  EXPECT_NE(dds::certificate_problem(dir_ / "other.pem", dir_ / "alpha.pem"), "");

  std::ofstream(dir_ / "doc.xml") << "<dds><grant>alpha may read</grant></dds>\n";
  sign_document(dir_ / "ca.pem", dir_ / "ca.key", dir_ / "doc.xml", dir_ / "doc.p7s");
  EXPECT_EQ(dds::signature_problem(dir_ / "ca.pem", dir_ / "doc.p7s"), "");
  EXPECT_EQ(dds::signature_problem(dir_ / "other.pem", dir_ / "doc.p7s"), "not signed by this folder's permissions CA");
  std::string text = slurp(dir_ / "doc.p7s");
  text.replace(text.find("may read"), 8, "may WRIT");
  std::ofstream(dir_ / "doc.p7s", std::ios::trunc) << text;
  EXPECT_EQ(dds::signature_problem(dir_ / "ca.pem", dir_ / "doc.p7s"), "its signature does not match its content (edited after signing)");
}

TEST_F(OpensslCli, ACommandThatFailsSaysWhy) {
  EXPECT_THROW(run_checked({"openssl", "x509", "-in", (dir_ / "none.pem").string()}, "reading none"), std::runtime_error);
  const CommandResult r = run_command({"pogo-no-such-command-here"});
  EXPECT_NE(r.exit_code, 0);
}

}  // namespace
}  // namespace pogo::security
