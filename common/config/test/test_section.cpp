// The readers of config::Section that the launch files and the emulator's file use besides numbers.
#include <gtest/gtest.h>

#include "pogo/config/param_file.hpp"

namespace pogo::config {
namespace {

std::string error_of(const std::string& yaml, void (*read)(Section&)) {
  Section s = ParamFile::from_string(yaml, "f.yaml").root();
  try {
    read(s);
  } catch (const ParamError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Section, BooleansAreTrueOrFalse) {
  Section s = ParamFile::from_string("a: true\nb: false\n", "f.yaml").root();
  EXPECT_TRUE(s.boolean("a"));
  EXPECT_FALSE(s.boolean("b"));
  s.finish();
  EXPECT_EQ(error_of("a: yes\n", [](Section& x) { x.boolean("a"); }),
            "f.yaml: key 'a': must be one of true, false, got 'yes'");
}

TEST(Section, NonEmptyWordsSayWhatTheyAre) {
  Section s = ParamFile::from_string("cmd: [a, 'b c']\n", "f.yaml").root();
  EXPECT_EQ(s.nonempty_words("cmd", "must be a command"), (std::vector<std::string>{"a", "b c"}));
  for (const char* bad : {"cmd: []\n", "cmd: x\n", "cmd: [a, '']\n", "cmd: [[a]]\n"}) {
    EXPECT_EQ(error_of(bad, [](Section& x) { x.nonempty_words("cmd", "must be a command"); }),
              "f.yaml: key 'cmd': must be a command")
        << bad;
  }
  EXPECT_EQ(error_of("cmd: []\n", [](Section& x) { (void)x.words("cmd"); }), "no error") << "words() allows []";
}

TEST(Section, ScalarMapsKeepTheFilesOrder) {
  Section s = ParamFile::from_string("env: {B: 1, A: two}\n", "f.yaml").root();
  const auto m = s.scalar_map("env");
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0], (std::pair<std::string, std::string>{"B", "1"}));
  EXPECT_EQ(m[1], (std::pair<std::string, std::string>{"A", "two"}));
  EXPECT_EQ(error_of("env: [a]\n", [](Section& x) { (void)x.scalar_map("env"); }),
            "f.yaml: key 'env': must be a mapping of names to values");
  EXPECT_EQ(error_of("env: {X: [1]}\n", [](Section& x) { (void)x.scalar_map("env"); }),
            "f.yaml: key 'env.X': must be a single value");
}

TEST(Section, ARenamedSectionSharesWhatWasRead) {
  Section list = ParamFile::from_string("items: [{name: a, x: 1}]\n", "f.yaml").root();
  Section item = list.sections("items").at(0);
  EXPECT_EQ(item.word("name"), "a");
  Section named = item.renamed("items[a]");
  EXPECT_EQ(named.positive("x"), 1.0);
  named.finish();  // name was read under the old name: not unknown here
  try {
    named.positive("y");
    FAIL() << "no error for a missing key";
  } catch (const ParamError& e) {
    EXPECT_STREQ(e.what(), "f.yaml: key 'items[a].y': missing");
  }
}

}  // namespace
}  // namespace pogo::config
