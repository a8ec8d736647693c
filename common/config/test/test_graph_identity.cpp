#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>

#include "pogo/config/graph_identity.hpp"

namespace pogo::config {
namespace {

TEST(GraphIdentity, KeysDifferInEveryPart) {
  const GraphIdentity a{87, "emulator-0123456789abcdef", 4026531840u};
  GraphIdentity b = a;
  EXPECT_EQ(a.key(), b.key());
  b.domain = 88;
  EXPECT_NE(a.key(), b.key());
  b = a;
  b.graph_id = "emulator-0123456789abcdee";
  EXPECT_NE(a.key(), b.key());
  b = a;
  b.netns = 4026532000u;
  EXPECT_NE(a.key(), b.key());
  b = a;
  b.graph_id.clear();
  EXPECT_NE(a.key(), b.key());
  EXPECT_EQ(a.key(), "domain-87-netns-4026531840-graph-emulator-0123456789abcdef");
  EXPECT_NE(b.describe().find("not started by pogo launch"), std::string::npos);
}

TEST(GraphIdentity, GraphIdsAreSafeInFileNames) {
  EXPECT_NO_THROW(validate_graph_id("emulator-0123456789abcdef"));
  for (const char* bad : {"", "a/b", "../x", "a b", "x\n"}) {
    EXPECT_THROW(validate_graph_id(bad), std::invalid_argument) << bad;
  }
  EXPECT_THROW(validate_graph_id(std::string(81, 'a')), std::invalid_argument);
  try {
    validate_graph_id("a/b");
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("POGO_GRAPH_ID"), std::string::npos);
  }
}

TEST(GraphIdentity, EachLaunchGetsItsOwnId) {
  const std::string a = new_graph_id("emulator two/vehicles");
  const std::string b = new_graph_id("emulator two/vehicles");
  EXPECT_NE(a, b);
  EXPECT_NO_THROW(validate_graph_id(a));
  EXPECT_EQ(a.rfind("emulator_two_vehicles-", 0), 0u) << a;
  EXPECT_NO_THROW(validate_graph_id(new_graph_id(std::string(200, 'g'))));
  EXPECT_NO_THROW(validate_graph_id(new_graph_id("")));
}

TEST(GraphIdentity, ThisGraphReadsTheEnvironmentAndTheNamespace) {
  ::setenv("POGO_GRAPH_ID", "g-1", 1);
  const GraphIdentity g = this_graph(5);
  EXPECT_EQ(g.domain, 5);
  EXPECT_EQ(g.graph_id, "g-1");
  EXPECT_NE(g.netns, 0u);  // Linux: /proc/self/ns/net
  ::setenv("POGO_GRAPH_ID", "g/1", 1);
  EXPECT_THROW(this_graph(5), std::invalid_argument);
  ::unsetenv("POGO_GRAPH_ID");
  EXPECT_TRUE(this_graph(5).graph_id.empty());
}

}  // namespace
}  // namespace pogo::config
