// When chunks close: by size, by log-time span, by the caller's clock, on flush; and that each closed
// chunk is in the file at once (a killed recorder loses only the open chunk).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "mcap_test_support.hpp"

namespace pogo::mcap::test {
namespace {

constexpr std::uint64_t kSecond = 1'000'000'000;

Writer open_writer(const std::string& path, WriterOptions options) {
  auto w = Writer::open(path, options);
  EXPECT_TRUE(w.ok());
  return std::move(w).value();
}

std::uint16_t add_test_channel(Writer& w) {
  const std::uint16_t schema = *w.add_schema("T", "omgidl", "struct T { long x; };");
  return *w.add_channel(schema, "t", "cdr");
}

TEST(Chunking, ClosesAChunkWhenItsUncompressedRecordsReachTheSize) {
  ScratchDir dir;
  WriterOptions o;
  o.chunk_size_bytes = 10'000;
  const std::string path = dir.file("size.mcap");
  Writer w = open_writer(path, o);
  const std::uint16_t ch = add_test_channel(w);
  const std::vector<std::uint8_t> data(100, 1);
  for (std::uint32_t i = 0; i < 1000; ++i) ASSERT_TRUE(w.write(ch, i, i, i, data).ok());
  ASSERT_TRUE(w.close().ok());

  auto r = Reader::open(path);
  ASSERT_TRUE(r.ok());
  const auto& chunks = r->info().chunk_indexes;
  const std::uint64_t record = 9 + 22 + 100;
  ASSERT_EQ(chunks.size(), (1000 * record) / (10'000 / record * record + record) + 1);
  for (std::size_t i = 0; i + 1 < chunks.size(); ++i) {
    EXPECT_GE(chunks[i].uncompressed_size, 10'000u);
    EXPECT_LT(chunks[i].uncompressed_size, 10'000u + record + 200);  // the first also holds Schema and Channel
  }
}

TEST(Chunking, ClosesAChunkWhenItsLogTimeSpanReachesTheDuration) {
  ScratchDir dir;
  WriterOptions o;
  o.chunk_duration_ns = kSecond;
  const std::string path = dir.file("duration.mcap");
  Writer w = open_writer(path, o);
  const std::uint16_t ch = add_test_channel(w);
  const std::vector<std::uint8_t> data(20, 1);
  for (std::uint32_t i = 0; i < 500; ++i) ASSERT_TRUE(w.write(ch, i, 5 * kSecond + i * 10'000'000ull, 0, data).ok());
  ASSERT_TRUE(w.close().ok());

  auto r = Reader::open(path);
  ASSERT_TRUE(r.ok());
  const auto& chunks = r->info().chunk_indexes;
  ASSERT_EQ(chunks.size(), 5u);  // 5 s at 100 Hz: 101 messages span 1 s
  for (std::size_t i = 0; i + 1 < chunks.size(); ++i) EXPECT_EQ(chunks[i].message_end_time - chunks[i].message_start_time, kSecond);
  EXPECT_LT(chunks.back().message_end_time - chunks.back().message_start_time, kSecond);
}

TEST(Chunking, TheCallersClockClosesAQuietChunkAndItIsInTheFileAtOnce) {
  ScratchDir dir;
  const std::string path = dir.file("quiet.mcap");
  Writer w = open_writer(path, WriterOptions{});
  const std::uint16_t ch = add_test_channel(w);
  const std::vector<std::uint8_t> data = {1, 2, 3};
  ASSERT_TRUE(w.write(ch, 7, 10 * kSecond, 10 * kSecond, data).ok());
  ASSERT_TRUE(w.close_chunk_if_older(10 * kSecond + kSecond / 2).ok());
  EXPECT_GT(w.open_chunk_bytes(), 0u);
  ASSERT_TRUE(w.close_chunk_if_older(5 * kSecond).ok());  // a clock behind the data closes nothing
  EXPECT_GT(w.open_chunk_bytes(), 0u);
  ASSERT_TRUE(w.close_chunk_if_older(11 * kSecond).ok());
  EXPECT_EQ(w.open_chunk_bytes(), 0u);
  EXPECT_EQ(w.statistics().chunk_count, 1u);

  // The writer is still open: the file is a recording in progress, readable up to the closed chunk.
  EXPECT_EQ(file_bytes(path).size(), w.bytes_written());
  auto r = Reader::open(path);
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r->info().has_summary);
  ASSERT_TRUE(r->info().damage_problem);
  EXPECT_EQ(*r->info().damage_problem, ReadProblem::kTruncated);
  EXPECT_EQ(r->info().statistics.message_count, 1u);
  const ReadBack back = read_all(*r);
  ASSERT_EQ(back.messages.size(), 1u);
  EXPECT_EQ(back.messages[0].sequence, 7u);
  EXPECT_EQ(back.messages[0].data, data);
  EXPECT_EQ(read_problem_of(back.status.error()), ReadProblem::kTruncated);

  ASSERT_TRUE(w.flush_chunk().ok());  // nothing open: no empty chunk
  EXPECT_EQ(w.statistics().chunk_count, 1u);
  ASSERT_TRUE(w.write(ch, 8, 12 * kSecond, 12 * kSecond, data).ok());
  ASSERT_TRUE(w.flush_chunk().ok());
  EXPECT_EQ(w.statistics().chunk_count, 2u);
}

TEST(Chunking, ASigkilledRecorderLeavesEveryClosedChunkReadable) {
  ScratchDir dir;
  const std::string path = dir.file("killed.mcap");
  int pipe_fds[2];
  ASSERT_EQ(::pipe(pipe_fds), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(pipe_fds[0]);
    WriterOptions o;
    o.chunk_size_bytes = 4096;
    auto w = Writer::open(path, o);
    if (!w) ::_exit(3);
    const std::uint16_t ch = add_test_channel(*w);
    const std::vector<std::uint8_t> data(100, 9);
    std::uint32_t in_closed_chunks = 0;
    for (std::uint32_t i = 0; i < 1000; ++i) {
      const std::uint32_t chunks = w->statistics().chunk_count;
      if (!w->write(ch, i, i * 1000ull, i * 1000ull, data)) ::_exit(4);
      if (w->statistics().chunk_count != chunks) in_closed_chunks = i + 1;
    }
    if (::write(pipe_fds[1], &in_closed_chunks, sizeof in_closed_chunks) != sizeof in_closed_chunks) ::_exit(6);
    ::raise(SIGKILL);  // mid-recording: 1000 messages, the last ones still in the open chunk
    ::_exit(5);
  }
  ::close(pipe_fds[1]);
  std::uint32_t in_closed_chunks = 0;
  ASSERT_EQ(::read(pipe_fds[0], &in_closed_chunks, sizeof in_closed_chunks), static_cast<ssize_t>(sizeof in_closed_chunks));
  ::close(pipe_fds[0]);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << status;

  auto r = Reader::open(path);
  ASSERT_TRUE(r.ok());
  const FileInfo& info = r->info();
  ASSERT_TRUE(info.damage_problem);
  EXPECT_EQ(*info.damage_problem, ReadProblem::kTruncated);
  EXPECT_EQ(info.readable_bytes, info.file_size);  // it ends on a record boundary
  EXPECT_GT(in_closed_chunks, 900u);
  EXPECT_LT(in_closed_chunks, 1000u);  // some were still in the open chunk
  EXPECT_EQ(info.statistics.message_count, in_closed_chunks);
  EXPECT_EQ(info.statistics.chunk_count, 31u);
  const ReadBack back = read_all(*r);
  ASSERT_EQ(back.messages.size(), info.statistics.message_count);
  for (std::size_t i = 0; i < back.messages.size(); ++i) ASSERT_EQ(back.messages[i].sequence, i);
}

}  // namespace
}  // namespace pogo::mcap::test
