#include <gtest/gtest.h>

#include "pogo/service/log_forwarder.hpp"

namespace pogo::service {
namespace {

TEST(LogQueue, LinesAreNumberedInOrderAndStampedWhenLogged) {
  LogQueue q;
  q.push(10, graph::LogSeverity::kInfo, "started");
  q.push(20, graph::LogSeverity::kWarning, "late");
  const auto lines = q.take("controller", "pogo-controller");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].serial, 1u);
  EXPECT_EQ(lines[1].serial, 2u);
  EXPECT_EQ(lines[1].stamp_ns, 20);
  EXPECT_EQ(lines[1].severity, graph::LogSeverity::kWarning);
  EXPECT_EQ(lines[0].instance, "controller");
  EXPECT_EQ(lines[0].service, "pogo-controller");
  EXPECT_TRUE(q.take("controller", "pogo-controller").empty());
  q.push(30, graph::LogSeverity::kError, "again");
  EXPECT_EQ(q.take("c", "s").at(0).serial, 3u);  // numbering goes on across takes
}

TEST(LogQueue, AFullQueueDropsTheOldestAndSaysHowManyWithTheNumbersGap) {
  LogQueue q;
  for (std::size_t i = 0; i < LogQueue::kMaxQueued + 5; ++i) q.push(static_cast<std::int64_t>(i), graph::LogSeverity::kInfo, std::to_string(i));
  const auto lines = q.take("i", "s");
  ASSERT_EQ(lines.size(), LogQueue::kMaxQueued);
  EXPECT_EQ(lines.front().text, "5");          // 0..4 dropped
  EXPECT_EQ(lines.front().serial, 6u);       // and their numbers with them
  EXPECT_EQ(lines.front().dropped, 5u);
  EXPECT_EQ(lines.back().serial, LogQueue::kMaxQueued + 5);
}

TEST(LogQueue, ATakeOfAFewLeavesTheRestForTheNextInOrder) {
  LogQueue q;
  for (int i = 0; i < 5; ++i) q.push(i, graph::LogSeverity::kInfo, std::to_string(i));
  const auto first = q.take("i", "s", 3);
  ASSERT_EQ(first.size(), 3u);
  EXPECT_EQ(first.back().text, "2");
  const auto rest = q.take("i", "s", 3);
  ASSERT_EQ(rest.size(), 2u);
  EXPECT_EQ(rest.front().text, "3");
  EXPECT_EQ(rest.front().serial, 4u);
}

TEST(LogQueue, ALongLineIsCutAtItsBoundOnACharactersStart) {
  LogQueue q;
  std::string text(LogQueue::kMaxText - 1, 'a');
  text += "\xc3\xa9\xc3\xa9";  // two-byte characters across the bound
  q.push(0, graph::LogSeverity::kInfo, text);
  const auto line = q.take("i", "s").at(0).text;
  EXPECT_EQ(line.size(), LogQueue::kMaxText - 1);  // the character that would cross the bound is left out whole
}

TEST(LogQueue, SpdlogLevelsMapToTheSeverities) {
  EXPECT_EQ(severity_of(spdlog::level::info), graph::LogSeverity::kInfo);
  EXPECT_EQ(severity_of(spdlog::level::warn), graph::LogSeverity::kWarning);
  EXPECT_EQ(severity_of(spdlog::level::err), graph::LogSeverity::kError);
  EXPECT_EQ(severity_of(spdlog::level::critical), graph::LogSeverity::kCritical);
}

}  // namespace
}  // namespace pogo::service
