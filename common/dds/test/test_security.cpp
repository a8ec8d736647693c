// The security folder as a participant reads it: missing files named before the middleware is asked, and the grants
// of a permissions document read as the builtin access control reads them (the first matching rule decides).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <fastdds/rtps/common/Locator.h>

#include "pogo/dds/participant.hpp"
#include "pogo/dds/security.hpp"

namespace pogo::dds {
namespace {

namespace fs = std::filesystem;

class SecurityFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/pogo-security-folder-XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const fs::path& file, const std::string& text) {
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
  }
  fs::path dir_;
};

TEST_F(SecurityFolder, AMissingFileIsNamed) {
  try {
    (void)security_properties(dir_, "pogo-controller");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("identity 'pogo-controller'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find((dir_ / "ca" / "identity_ca.pem").string() + " does not exist"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)security_properties(dir_, "../etc"), std::invalid_argument);
}

TEST_F(SecurityFolder, PropertiesTurnOnTheThreeBuiltinPlugins) {
  const SecurityFiles f = security_files(dir_, "tool-goal");
  for (const auto& file : {f.identity_ca, f.permissions_ca, f.governance, f.certificate, f.private_key, f.permissions}) write(file, "x");
  const auto props = security_properties(dir_, "tool-goal");
  const auto value = [&](const std::string& name) {
    for (const auto& [n, v] : props) {
      if (n == name) return v;
    }
    return std::string("(none)");
  };
  EXPECT_EQ(value("dds.sec.auth.plugin"), "builtin.PKI-DH");
  EXPECT_EQ(value("dds.sec.access.plugin"), "builtin.Access-Permissions");
  EXPECT_EQ(value("dds.sec.crypto.plugin"), "builtin.AES-GCM-GMAC");
  EXPECT_EQ(value("dds.sec.auth.builtin.PKI-DH.identity_certificate"), "file://" + f.certificate.string());
  EXPECT_EQ(value("dds.sec.access.builtin.Access-Permissions.permissions"), "file://" + f.permissions.string());
}

TEST_F(SecurityFolder, ASecuredParticipantKeepsTheLoopbackOnlyProfile) {
  const SecurityFiles f = security_files(dir_, "tool-topic");
  for (const auto& file : {f.identity_ca, f.permissions_ca, f.governance, f.certificate, f.private_key, f.permissions}) write(file, "x");
  DdsConfig config = tool_config("tool-topic");
  config.profiles_file = POGO_DEPLOY_DIR "/dds/profiles.xml";
  const auto plain = participant_qos(config, "");
  const auto secured = participant_qos(config, dir_.string());
  for (const auto* q : {&plain, &secured}) {
    EXPECT_FALSE(q->transport().use_builtin_transports);
    const auto& b = q->wire_protocol().builtin;
    ASSERT_EQ(b.metatrafficUnicastLocatorList.size(), 1u);
    EXPECT_EQ(eprosima::fastrtps::rtps::IPLocator::toIPv4string(*b.metatrafficUnicastLocatorList.begin()), "127.0.0.1");
    EXPECT_EQ(b.metatrafficMulticastLocatorList.size(), 0u);
    ASSERT_EQ(b.initialPeersList.size(), 1u);
    EXPECT_EQ(eprosima::fastrtps::rtps::IPLocator::toIPv4string(*b.initialPeersList.begin()), "127.0.0.1");
    EXPECT_EQ(q->wire_protocol().builtin.discovery_config.leaseDuration.seconds, 600) << "the tool profile's lease";
  }
  EXPECT_EQ(plain.properties().properties().size() + 9, secured.properties().properties().size());
  config.identity.clear();
  EXPECT_THROW((void)participant_qos(config, dir_.string()), std::invalid_argument);
}

TEST_F(SecurityFolder, GrantsAreReadRuleByRule) {
  write(security_files(dir_, "tool-play").permissions,
        "Content-Type: text/plain\n\n<dds><permissions><grant name=\"tool-play\">"
        "<deny_rule><domains/><publish><topics><topic>pogo/command</topic></topics></publish></deny_rule>"
        "<allow_rule><domains/><publish><topics><topic>*</topic></topics></publish>"
        "<subscribe><topics><topic>pogo/*</topic></topics></subscribe></allow_rule>"
        "<default>DENY</default></grant></permissions></dds>\n");
  EXPECT_FALSE(security_grants(dir_, "tool-play", "pogo/command", true));
  EXPECT_TRUE(security_grants(dir_, "tool-play", "pogo/state", true));
  EXPECT_TRUE(security_grants(dir_, "tool-play", "pogo/command", false));
  EXPECT_FALSE(security_grants(dir_, "tool-play", "other/topic", false));
  EXPECT_FALSE(security_grants(dir_, "tool-nobody", "pogo/state", false)) << "no document: nothing granted";
}

TEST_F(SecurityFolder, PermissionsAreForTheIdentityAndNow) {
  const auto file = dir_ / "permissions.p7s";
  write(file, "<grant><subject_name>CN=tool-goal,O=PogoDrone</subject_name><validity><not_before>2026-01-01T00:00:00"
              "</not_before><not_after>2027-01-01T00:00:00</not_after></validity></grant>");
  EXPECT_EQ(permissions_problem(file, "tool-goal", "2026-06-01T12:00:00"), "");
  EXPECT_EQ(permissions_problem(file, "tool-topic", "2026-06-01T12:00:00"),
            "its grant is for 'CN=tool-goal,O=PogoDrone', not CN=tool-topic,O=PogoDrone");
  EXPECT_EQ(permissions_problem(file, "tool-goal", "2027-01-01T00:00:01"),
            "valid from 2026-01-01T00:00:00 to 2027-01-01T00:00:00 (UTC), not now (2027-01-01T00:00:01)");
  EXPECT_NE(permissions_problem(file, "tool-goal", "2025-12-31T23:59:59"), "");
}

TEST(Security, IdentityNames) {
  EXPECT_TRUE(valid_identity_name("pogo-controller"));
  EXPECT_TRUE(valid_identity_name("tool-goal2"));
  EXPECT_FALSE(valid_identity_name(""));
  EXPECT_FALSE(valid_identity_name("Tool"));
  EXPECT_FALSE(valid_identity_name("2tool"));
  EXPECT_FALSE(valid_identity_name("a/b"));
  EXPECT_FALSE(valid_identity_name(std::string(65, 'a')));
  EXPECT_EQ(security_subject("pogo-controller"), "CN=pogo-controller,O=PogoDrone");
}

TEST(Security, TheFolderComesFromTheOptionElseTheEnvironment) {
  ::setenv("POGO_SECURE", "/from/env", 1);
  EXPECT_EQ(resolve_security_dir("/given"), "/given");
  EXPECT_EQ(resolve_security_dir(""), "/from/env");
  ::unsetenv("POGO_SECURE");
  EXPECT_EQ(resolve_security_dir(""), "");
  ::setenv("POGO_IDENTITY", "tool-topic", 1);
  EXPECT_EQ(resolve_tool_identity("tool-goal"), "tool-topic");
  ::unsetenv("POGO_IDENTITY");
  EXPECT_EQ(resolve_tool_identity("tool-goal"), "tool-goal");
}

}  // namespace
}  // namespace pogo::dds
