// The roles table and the documents made from it: the grants the issue asks for, and the XML the builtin access
// control reads (its first matching rule decides, so a deny must come before the allow).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include "pogo/dds/security.hpp"
#include "pogo/security/documents.hpp"
#include "pogo/security/roles.hpp"

namespace pogo::security {
namespace {

/// Whether `identity`'s permissions, as init writes them, let it publish `topic`: read back rule by rule by the same
/// reader a refused participant uses (dds::security_grants).
bool publishes(const std::string& identity, const std::string& topic) {
  const Role* r = find_role(identity);
  if (r == nullptr) return false;
  char pattern[] = "/tmp/pogo-roles-XXXXXX";
  if (mkdtemp(pattern) == nullptr) return false;
  const std::filesystem::path dir = pattern;
  const auto file = dds::security_files(dir, identity).permissions;
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file) << permissions_xml(*r, dds::security_subject(identity), {"2026-01-01T00:00:00", "2027-01-01T00:00:00"});
  const bool granted = dds::security_grants(dir, identity, topic, true);
  std::filesystem::remove_all(dir);
  return granted;
}

TEST(Roles, OnlyTheOwnersWriteWhatFliesAVehicle) {
  std::set<std::string> command_writers, pose_writers, goal_writers, request_writers;
  for (const Role& r : graph_roles()) {
    if (publishes(r.identity, "pogo/command")) command_writers.insert(r.identity);
    if (publishes(r.identity, "pogo/mocap/pose")) pose_writers.insert(r.identity);
    if (publishes(r.identity, "pogo/goal")) goal_writers.insert(r.identity);
    if (publishes(r.identity, "pogo/goal/request")) request_writers.insert(r.identity);
  }
  EXPECT_EQ(command_writers, std::set<std::string>{"pogo-controller"});
  EXPECT_EQ(pose_writers, std::set<std::string>{"pogo-mocap-bridge"});
  EXPECT_EQ(goal_writers, std::set<std::string>{"pogo-controller"});
  // pogo-foxglove-control: the live view with control.enabled; its read-only twin may not.
  EXPECT_EQ(request_writers, (std::set<std::string>{"tool-goal", "tool-mission", "tool-experiment", "tool-bench", "pogo-foxglove-control"}));
  EXPECT_FALSE(publishes("tool-topic", "pogo/goal/request"));
  EXPECT_FALSE(publishes("pogo-foxglove-bridge", "pogo/goal/request"));
  EXPECT_FALSE(publishes("pogo-recorder", "pogo/command"));
  EXPECT_FALSE(publishes("tool-play", "pogo/state")) << "a played state could be taken for the live one";
  EXPECT_TRUE(publishes("tool-play", "replay/pogo/state"));
  EXPECT_TRUE(publishes("tool-bench", "pogo/bench/one_hop"));
}

TEST(Roles, NamesAreUniqueAndValid) {
  std::set<std::string> names;
  for (const Role& r : graph_roles()) {
    EXPECT_TRUE(dds::valid_identity_name(r.identity)) << r.identity;
    EXPECT_TRUE(names.insert(r.identity).second) << r.identity << " twice";
  }
  for (const char* service : {"pogo-mocap-bridge", "pogo-estimator", "pogo-controller", "pogo-radio-bridge", "pogo-emulator",
                              "pogo-recorder"}) {
    EXPECT_NE(find_role(service), nullptr) << service;
  }
  EXPECT_EQ(find_role("pogo-intruder"), nullptr);
}

TEST(Roles, TheRecorderReadsEverything) {
  const Role* r = find_role("pogo-recorder");
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->subscribe, std::vector<std::string>{"*"});
}

TEST(Documents, PermissionsPutTheDenyFirstAndDenyByDefault) {
  const Role* play = find_role("tool-play");
  ASSERT_NE(play, nullptr);
  const std::string xml = permissions_xml(*play, dds::security_subject("tool-play"), {"2026-01-01T00:00:00", "2027-01-01T00:00:00"});
  EXPECT_NE(xml.find("<subject_name>CN=tool-play,O=PogoDrone</subject_name>"), std::string::npos);
  EXPECT_NE(xml.find("<not_after>2027-01-01T00:00:00</not_after>"), std::string::npos);
  const auto deny = xml.find("<deny_rule>"), allow = xml.find("<allow_rule>");
  ASSERT_NE(deny, std::string::npos);
  ASSERT_NE(allow, std::string::npos);
  EXPECT_LT(deny, allow);
  EXPECT_NE(xml.find("<topic>pogo/*</topic>", deny), std::string::npos);
  EXPECT_LT(xml.find("<topic>pogo/*</topic>", deny), allow);
  EXPECT_NE(xml.find("<default>DENY</default>"), std::string::npos);
}

TEST(Documents, AReadOnlyToolHasNoPublishRule) {
  const std::string xml = permissions_xml(*find_role("tool-topic"), "CN=tool-topic,O=PogoDrone", {"a", "b"});
  EXPECT_EQ(xml.find("<publish>"), std::string::npos);
  EXPECT_NE(xml.find("<subscribe><topics><topic>pogo/*</topic></topics></subscribe>"), std::string::npos);
}

TEST(Documents, GovernanceEncryptsEverything) {
  const std::string xml = governance_xml();
  EXPECT_NE(xml.find("<allow_unauthenticated_participants>false</allow_unauthenticated_participants>"), std::string::npos);
  for (const char* kind : {"discovery_protection_kind", "liveliness_protection_kind", "rtps_protection_kind",
                           "metadata_protection_kind", "data_protection_kind"}) {
    EXPECT_NE(xml.find(std::string("<") + kind + ">ENCRYPT<"), std::string::npos) << kind;
  }
  EXPECT_NE(xml.find("<topic_expression>*</topic_expression>"), std::string::npos);
}

TEST(Documents, TimesAreUtcInTheDocumentsForm) {
  EXPECT_EQ(document_time(0), "1970-01-01T00:00:00");
  EXPECT_EQ(document_time(1798243200), "2026-12-26T00:00:00");
  EXPECT_THROW(document_time(-1), std::invalid_argument);
}

TEST(Documents, SpecialCharactersAreEscaped) {
  Role r{"x", "a <b> & c", {"p&q"}, {}, {}};
  const std::string xml = permissions_xml(r, "CN=x", {"a", "b"});
  EXPECT_NE(xml.find("<topic>p&amp;q</topic>"), std::string::npos);
  EXPECT_NE(xml.find("a &lt;b&gt; &amp; c"), std::string::npos);
}

}  // namespace
}  // namespace pogo::security
