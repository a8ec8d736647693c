// When each recorded message is due: rate, --start / --end windows, loop passes, option errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "pogo/play/playback_schedule.hpp"

namespace pogo::play {
namespace {

constexpr std::uint64_t kFirst = 1'700'000'000'000'000'000ULL;  // a graph-clock log time, ns
constexpr std::uint64_t kSecond = 1'000'000'000ULL;

std::string error_of(const PlaybackOptions& o, std::uint64_t first = kFirst, std::uint64_t last = kFirst + 10 * kSecond) {
  try {
    (void)play_window(first, last, o);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

PlaybackOptions with(double rate, std::optional<double> start = {}, std::optional<double> end = {}, bool loop = false) {
  PlaybackOptions o;
  o.rate = rate;
  o.start_s = start;
  o.end_s = end;
  o.loop = loop;
  return o;
}

TEST(PlaybackOptions, OutOfRangeOptionsNameTheOption) {
  EXPECT_NE(error_of(with(0.0)).find("--rate"), std::string::npos);
  EXPECT_NE(error_of(with(-1.0)).find("--rate"), std::string::npos);
  EXPECT_NE(error_of(with(std::nan(""))).find("--rate"), std::string::npos);
  EXPECT_NE(error_of(with(std::numeric_limits<double>::infinity())).find("--rate"), std::string::npos);
  EXPECT_NE(error_of(with(1.0, -0.5)).find("--start"), std::string::npos);
  EXPECT_NE(error_of(with(1.0, {}, -1.0)).find("--end"), std::string::npos);
  EXPECT_NE(error_of(with(1.0, 3.0, 2.0)).find("--end: 2 s is before --start 3 s"), std::string::npos);
  EXPECT_NE(error_of(with(1.0, 11.0)).find("--start: 11 s is after the recording's end (10 s)"), std::string::npos);
  EXPECT_NE(error_of(with(1.0, 4.0, 4.0, true)).find("--loop"), std::string::npos) << "nothing to repeat";
  EXPECT_NE(error_of(with(1.0, {}, {}, true), kFirst, kFirst).find("--loop"), std::string::npos) << "one message";
  EXPECT_THROW(Schedule(PlayWindow{kFirst, kFirst + 1}, 0.0, 0), std::invalid_argument);
  EXPECT_EQ(error_of(with(1e-3, 0.0, 10.0, true)), "");
}

TEST(PlayWindow, StartAndEndAreSecondsFromTheFirstMessage) {
  const std::uint64_t last = kFirst + 10 * kSecond;
  const PlayWindow all = play_window(kFirst, last, with(1.0));
  EXPECT_EQ(all.start_ns, kFirst);
  EXPECT_EQ(all.end_ns, last);
  const PlayWindow middle = play_window(kFirst, last, with(1.0, 2.5, 4.0));
  EXPECT_EQ(middle.start_ns, kFirst + 2'500'000'000ULL);
  EXPECT_EQ(middle.end_ns, kFirst + 4 * kSecond);
  EXPECT_EQ(middle.span_ns(), 1'500'000'000ULL);
  EXPECT_TRUE(middle.contains(kFirst + 4 * kSecond));
  EXPECT_FALSE(middle.contains(kFirst + 4 * kSecond + 1));
  EXPECT_EQ(play_window(kFirst, last, with(1.0, {}, 99.0)).end_ns, last) << "--end past the last message";
  EXPECT_EQ(play_window(kFirst, last, with(1.0, 10.0)).start_ns, last) << "--start at the very end: the last message";
  const PlayWindow instant = play_window(kFirst, last, with(1.0, 3.0, 3.0));
  EXPECT_EQ(instant.span_ns(), 0u) << "an instant plays once without --loop";
}

TEST(Schedule, RecordedGapsPlayStretchedByOneOverTheRate) {
  const PlayWindow w{kFirst, kFirst + 10 * kSecond};
  const std::int64_t start = 5'000'000'000;  // the caller's CLOCK_MONOTONIC
  const Schedule real_time(w, 1.0, start);
  EXPECT_EQ(real_time.due_ns(kFirst), start);
  EXPECT_EQ(real_time.due_ns(kFirst + 1), start + 1) << "nanosecond-exact at graph-clock magnitudes";
  EXPECT_EQ(real_time.due_ns(kFirst + 3'000'000'007ULL), start + 3'000'000'007LL);
  const Schedule twice(w, 2.0, start);
  EXPECT_EQ(twice.due_ns(kFirst + 3 * kSecond), start + 1'500'000'000LL);
  const Schedule half(w, 0.5, start);
  EXPECT_EQ(half.due_ns(kFirst + 3 * kSecond), start + 6'000'000'000LL);
  const Schedule slow(w, 0.3, start);
  EXPECT_EQ(slow.due_ns(kFirst + 3 * kSecond), start + 10'000'000'000LL);
}

TEST(Schedule, AWindowPlaysFromTheStartInstant) {
  // 200 Hz for 10 s; --start 1 --end 2 --rate 2: 201 messages, 2.5 ms apart, the first at once.
  std::vector<std::uint64_t> log_times;
  for (int i = 0; i <= 2000; ++i) log_times.push_back(kFirst + static_cast<std::uint64_t>(i) * 5'000'000ULL);
  const PlayWindow w = play_window(log_times.front(), log_times.back(), with(2.0, 1.0, 2.0));
  const Schedule s(w, 2.0, 0);
  std::vector<std::int64_t> due;
  for (const std::uint64_t t : log_times) {
    if (w.contains(t)) due.push_back(s.due_ns(t));
  }
  ASSERT_EQ(due.size(), 201u);
  EXPECT_EQ(due.front(), 0);
  for (std::size_t i = 1; i < due.size(); ++i) EXPECT_EQ(due[i] - due[i - 1], 2'500'000) << i;
  EXPECT_EQ(due.back(), 500'000'000);
}

TEST(Schedule, LoopPassesFollowEachOtherByTheWindowSpan) {
  const PlayWindow w{kFirst + 2 * kSecond, kFirst + 5 * kSecond};  // --start 2 --end 5
  const Schedule s(w, 1.5, 100);
  EXPECT_EQ(s.pass_start_ns(0), 100);
  EXPECT_EQ(s.pass_start_ns(1), 100 + 2'000'000'000LL);
  EXPECT_EQ(s.pass_start_ns(7), 100 + 14'000'000'000LL);
  EXPECT_EQ(s.due_ns(kFirst + 3 * kSecond, 0), 100 + 666'666'667LL);
  EXPECT_EQ(s.due_ns(kFirst + 3 * kSecond, 1), 100 + 2'666'666'667LL);
  EXPECT_EQ(s.due_ns(w.end_ns, 0), s.pass_start_ns(1)) << "a pass ends where the next begins";
  // Many passes do not drift: pass k starts k spans later, to the nanosecond.
  const Schedule real_time(w, 1.0, 0);
  EXPECT_EQ(real_time.pass_start_ns(1'000'000), 3'000'000'000'000'000LL);
}

}  // namespace
}  // namespace pogo::play
