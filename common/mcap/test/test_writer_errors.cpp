// The writer never leaves a silently short file: I/O failures are kIo errors that stick; misuse is an
// error; close() is idempotent; the destructor closes.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>

#include <cerrno>
#include <cstring>

#include "mcap_test_support.hpp"

namespace pogo::mcap::test {
namespace {

TEST(WriterErrors, AFullDiskIsAnIoErrorNamingThePathAndTheReason) {
  auto w = Writer::open("/dev/full", WriterOptions{});  // writing the Header already fails
  ASSERT_FALSE(w.ok());
  EXPECT_EQ(w.error().code, pogo::proto::Errc::kIo);
  EXPECT_NE(w.error().message.find("/dev/full"), std::string::npos) << w.error().message;
  EXPECT_NE(w.error().message.find(std::strerror(ENOSPC)), std::string::npos) << w.error().message;
}

TEST(WriterErrors, AFolderThatDoesNotExistIsAnIoError) {
  auto w = Writer::open("/nonexistent/folder/x.mcap", WriterOptions{});
  ASSERT_FALSE(w.ok());
  EXPECT_EQ(w.error().code, pogo::proto::Errc::kIo);
  EXPECT_NE(w.error().message.find(std::strerror(ENOENT)), std::string::npos);
}

/// The file-size limit makes write(2) fail mid-recording (EFBIG), as a full disk would.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    ::getrlimit(RLIMIT_FSIZE, &saved_);
    old_handler_ = ::signal(SIGXFSZ, SIG_IGN);
    rlimit limit = saved_;
    limit.rlim_cur = bytes;
    ::setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &saved_);
    ::signal(SIGXFSZ, old_handler_);
  }

 private:
  rlimit saved_{};
  sighandler_t old_handler_;
};

TEST(WriterErrors, AFailedWriteMidRecordingSticksAndCloseReportsIt) {
  ScratchDir dir;
  const std::string path = dir.file("limited.mcap");
  pogo::proto::Error first{pogo::proto::Errc::kTimeout, ""};
  std::uint64_t written = 0;
  {
    FileSizeLimit limit(64 * 1024);
    WriterOptions o;
    o.compression = Compression::kNone;
    o.chunk_size_bytes = 4096;
    auto w = Writer::open(path, o);
    ASSERT_TRUE(w.ok());
    const std::uint16_t ch = *w->add_channel(0, "t", "raw");
    const std::vector<std::uint8_t> data(200, 3);
    std::uint32_t i = 0;
    for (; i < 10'000; ++i) {
      auto s = w->write(ch, i, i, i, data);
      if (!s) {
        first = s.error();
        break;
      }
    }
    ASSERT_LT(i, 10'000u) << "the limit never bit";
    EXPECT_EQ(first.code, pogo::proto::Errc::kIo);
    EXPECT_NE(first.message.find(path), std::string::npos);
    EXPECT_NE(first.message.find(std::strerror(EFBIG)), std::string::npos) << first.message;
    auto again = w->write(ch, i, i, i, data);  // sticks
    ASSERT_FALSE(again.ok());
    EXPECT_EQ(again.error().message, first.message);
    EXPECT_FALSE(w->add_metadata("x", {}).ok());
    auto closed = w->close();
    ASSERT_FALSE(closed.ok());
    EXPECT_EQ(closed.error().message, first.message);
    EXPECT_FALSE(w->close().ok());  // and again
    written = w->bytes_written();
  }
  // What did reach the file is a readable, cut recording.
  auto r = Reader::open(path);
  ASSERT_TRUE(r.ok());
  EXPECT_LE(r->info().file_size, 64u * 1024);
  EXPECT_EQ(r->info().file_size, written);
  ASSERT_TRUE(r->info().damage_problem);
  EXPECT_EQ(*r->info().damage_problem, ReadProblem::kTruncated);
  EXPECT_GT(r->info().statistics.message_count, 200u);
}

TEST(WriterErrors, CloseIsIdempotentAndLaterCallsAreErrors) {
  ScratchDir dir;
  const std::string path = dir.file("twice.mcap");
  auto w = Writer::open(path, WriterOptions{});
  ASSERT_TRUE(w.ok());
  const std::uint16_t ch = *w->add_channel(0, "t", "raw");
  ASSERT_TRUE(w->write(ch, 0, 1, 1, std::vector<std::uint8_t>{1}).ok());
  ASSERT_TRUE(w->close().ok());
  const auto bytes = file_bytes(path);
  ASSERT_TRUE(w->close().ok());
  EXPECT_EQ(file_bytes(path), bytes);
  EXPECT_EQ(w->bytes_written(), bytes.size());
  EXPECT_FALSE(w->is_open());
  auto late = w->write(ch, 1, 2, 2, std::vector<std::uint8_t>{2});
  ASSERT_FALSE(late.ok());
  EXPECT_EQ(late.error().code, pogo::proto::Errc::kClosed);
  EXPECT_FALSE(w->add_channel(0, "u", "raw").ok());
  EXPECT_FALSE(w->flush_chunk().ok());
  auto r = Reader::open(path);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r->info().complete);
  EXPECT_EQ(r->info().statistics.message_count, 1u);
}

TEST(WriterErrors, MisuseIsAnErrorAndLeavesTheWriterUsable) {
  ScratchDir dir;
  const std::string path = dir.file("misuse.mcap");
  auto w = Writer::open(path, WriterOptions{});
  ASSERT_TRUE(w.ok());
  EXPECT_EQ(w->add_channel(3, "t", "cdr").error().code, pogo::proto::Errc::kBadValue);  // no schema 3
  EXPECT_EQ(w->write(1, 0, 0, 0, {}).error().code, pogo::proto::Errc::kBadValue);      // no channel 1 yet
  EXPECT_EQ(w->write(0, 0, 0, 0, {}).error().code, pogo::proto::Errc::kBadValue);
  const std::uint16_t ch = *w->add_channel(0, "t", "raw");
  EXPECT_EQ(ch, 1u);
  WriterOptions huge;
  huge.chunk_size_bytes = kMaxChunkSizeBytes + 1;
  auto refused = Writer::open(dir.file("huge.mcap"), huge);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("WriterOptions.chunk_size_bytes"), std::string::npos);
  EXPECT_TRUE(w->write(ch, 0, 0, 0, {}).ok());  // an empty message is fine
  EXPECT_TRUE(w->close().ok());
}

TEST(WriterErrors, TheDestructorAndMoveAssignmentCloseTheFile) {
  ScratchDir dir;
  const std::string a = dir.file("a.mcap");
  const std::string b = dir.file("b.mcap");
  {
    auto w = Writer::open(a, WriterOptions{});
    ASSERT_TRUE(w.ok());
    Writer moved = std::move(w).value();
    const std::uint16_t ch = *moved.add_channel(0, "t", "raw");
    ASSERT_TRUE(moved.write(ch, 0, 5, 5, std::vector<std::uint8_t>{1, 2}).ok());
    auto other = Writer::open(b, WriterOptions{});
    ASSERT_TRUE(other.ok());
    moved = std::move(other).value();  // closes a.mcap
    auto ra = Reader::open(a);
    ASSERT_TRUE(ra.ok());
    EXPECT_TRUE(ra->info().complete);
    EXPECT_EQ(ra->info().statistics.message_count, 1u);
  }
  auto rb = Reader::open(b);
  ASSERT_TRUE(rb.ok());
  EXPECT_TRUE(rb->info().complete);
}

TEST(WriterErrors, ReadingAMissingFileIsAnIoError) {
  auto r = Reader::open("/nonexistent/x.mcap");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(read_problem_of(r.error()), ReadProblem::kIo);
  EXPECT_EQ(r.error().code, pogo::proto::Errc::kIo);
  auto d = Reader::open("/tmp");
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(read_problem_of(d.error()), ReadProblem::kIo);
}

}  // namespace
}  // namespace pogo::mcap::test
