// --topics (exact names and globs) and --remap (FROM=TO) on recorded topic names.
#include <gtest/gtest.h>

#include "pogo/play/topic_selection.hpp"

namespace pogo::play {
namespace {

const std::vector<std::string> kRecorded = {"pogo/mocap/pose", "pogo/state", "pogo/command", "pogo/status",
                                            "pogo/emulator/truth"};

std::vector<std::string> selected(const TopicSelection& s) {
  std::vector<std::string> out;
  for (const auto& t : kRecorded) {
    if (s.selects(t)) out.push_back(t);
  }
  return out;
}

TEST(TopicSelection, NoPatternSelectsEveryTopic) { EXPECT_EQ(selected(TopicSelection{}), kRecorded); }

TEST(TopicSelection, ExactNamesAndGlobsMatchWholeNames) {
  EXPECT_EQ(selected(TopicSelection({"pogo/state", "pogo/command"})), (std::vector<std::string>{"pogo/state", "pogo/command"}));
  EXPECT_EQ(selected(TopicSelection({"pogo/stat"})), std::vector<std::string>{}) << "not a prefix match";
  EXPECT_EQ(selected(TopicSelection({"pogo/emulator/*"})), std::vector<std::string>{"pogo/emulator/truth"});
  EXPECT_EQ(selected(TopicSelection({"pogo/*"})), kRecorded) << "* crosses '/'";
  EXPECT_EQ(selected(TopicSelection({"pogo/stat?"})), (std::vector<std::string>{"pogo/state"}));
  EXPECT_EQ(selected(TopicSelection({"pogo/stat[eu]*"})), (std::vector<std::string>{"pogo/state", "pogo/status"}));
  EXPECT_EQ(selected(TopicSelection({"*pose", "pogo/command"})), (std::vector<std::string>{"pogo/mocap/pose", "pogo/command"}));
}

TEST(TopicSelection, PatternsThatMatchNothingAreReported) {
  const TopicSelection s({"pogo/state", "pogo/sttae", "pogo/radio/*"});
  EXPECT_EQ(s.unmatched(kRecorded), (std::vector<std::string>{"pogo/sttae", "pogo/radio/*"}));
  EXPECT_THROW(TopicSelection({"pogo/state", ""}), std::invalid_argument);
}

TEST(TopicRemap, RenamesExactTopicsAndLeavesTheRest) {
  const TopicRemap r({"pogo/mocap/pose=replay/pose", "pogo/state=pogo/state_recorded"});
  EXPECT_EQ(r.apply("pogo/mocap/pose"), "replay/pose");
  EXPECT_EQ(r.apply("pogo/state"), "pogo/state_recorded");
  EXPECT_EQ(r.apply("pogo/command"), "pogo/command");
  EXPECT_EQ(r.apply("pogo/mocap"), "pogo/mocap") << "whole names only";
  EXPECT_EQ(TopicRemap{}.apply("pogo/state"), "pogo/state");
  EXPECT_EQ(r.unmatched({"pogo/state"}), std::vector<std::string>{"pogo/mocap/pose"});
}

TEST(TopicRemap, MalformedRulesNameTheRule) {
  const auto message = [](const std::vector<std::string>& rules) {
    try {
      TopicRemap r(rules);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message({"pogo/state"}), "--remap 'pogo/state': expected FROM=TO");
  EXPECT_EQ(message({"=x"}), "--remap '=x': empty topic name");
  EXPECT_EQ(message({"x="}), "--remap 'x=': empty topic name");
  EXPECT_EQ(message({"a=b", "a=c"}), "--remap 'a=c': topic 'a' is remapped twice");
}

}  // namespace
}  // namespace pogo::play
