// Damaged bytes give the documented ReadProblem, deliver what precedes the damage, and never crash.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "mcap_test_support.hpp"

namespace pogo::mcap::test {
namespace {

struct Sample {
  Recording rec;
  std::vector<std::uint8_t> bytes;
  std::vector<ChunkIndex> chunks;
};

Sample sample(Compression compression, std::size_t messages = 1000) {
  ScratchDir dir;
  RecordingSpec spec;
  spec.options.compression = compression;
  spec.options.chunk_size_bytes = 8 * 1024;
  spec.messages = messages;
  const std::string path = dir.file("sample.mcap");
  Sample s;
  s.rec = write_recording(path, spec);
  s.bytes = file_bytes(path);
  auto r = Reader::from_bytes(s.bytes);
  EXPECT_TRUE(r.ok());
  if (r.ok()) s.chunks = r->info().chunk_indexes;
  return s;
}

/// The bytes up to the end of chunk `n`'s message indexes: a recording killed after that chunk.
std::vector<std::uint8_t> cut_after_chunk(const Sample& s, std::size_t n) {
  const auto& c = s.chunks[n];
  return {s.bytes.begin(), s.bytes.begin() + static_cast<std::ptrdiff_t>(c.chunk_start_offset + c.chunk_length + c.message_index_length)};
}

std::vector<Written> messages_before_chunk(const Sample& s, std::uint32_t n) {
  std::vector<Written> out;
  for (const auto& m : s.rec.messages) {
    if (m.chunk < n) out.push_back(m);
  }
  return in_log_time_order(out);
}

/// Offset of the records field of a Chunk record (after its fixed fields and compression string).
std::uint64_t chunk_records_offset(const std::vector<std::uint8_t>& bytes, const ChunkIndex& c) {
  const std::uint64_t compression_at = c.chunk_start_offset + 9 + 8 + 8 + 8 + 4;
  std::uint32_t len = 0;
  std::memcpy(&len, bytes.data() + compression_at, 4);
  return compression_at + 4 + len + 8;
}

TEST(Corruption, AFlippedByteInAnIndexedChunkIsABadCrcAfterTheEarlierMessages) {
  Sample s = sample(Compression::kNone);
  ASSERT_GT(s.chunks.size(), 10u);
  auto bytes = s.bytes;
  bytes[chunk_records_offset(bytes, s.chunks[5]) + 100] ^= 0x01;
  auto reader = Reader::from_bytes(bytes);
  ASSERT_TRUE(reader.ok());
  EXPECT_TRUE(reader->info().has_summary);  // the summary is intact; the damage shows when reading
  const ReadBack back = read_all(*reader);
  ASSERT_FALSE(back.status.ok());
  EXPECT_EQ(read_problem_of(back.status.error()), ReadProblem::kBadCrc) << back.status.error().message;
  EXPECT_NE(back.status.error().message.find(std::to_string(s.chunks[5].chunk_start_offset)), std::string::npos);
  const auto before = messages_before_chunk(s, 5);
  ASSERT_GT(before.size(), 100u);  // the sample has no jitter: chunk 5's messages all come after these
  EXPECT_EQ(back.messages, before);
}

TEST(Corruption, AFlippedByteInAScannedChunkStopsTheScanThere) {
  Sample s = sample(Compression::kNone);
  auto bytes = cut_after_chunk(s, 8);
  bytes[chunk_records_offset(bytes, s.chunks[4]) + 10] ^= 0x80;
  auto reader = Reader::from_bytes(bytes);
  ASSERT_TRUE(reader.ok());
  const FileInfo& info = reader->info();
  ASSERT_TRUE(info.damage_problem);
  EXPECT_EQ(*info.damage_problem, ReadProblem::kBadCrc);
  EXPECT_EQ(info.readable_bytes, s.chunks[4].chunk_start_offset);
  EXPECT_EQ(info.statistics.chunk_count, 4u);
  const ReadBack back = read_all(*reader);
  EXPECT_EQ(back.messages, messages_before_chunk(s, 4));
  EXPECT_EQ(read_problem_of(back.status.error()), ReadProblem::kBadCrc);
}

TEST(Corruption, BadMagicIsNotMcap) {
  Sample s = sample(Compression::kZstd, 100);
  auto bytes = s.bytes;
  bytes[1] = 'X';
  auto reader = Reader::from_bytes(bytes, "bad.mcap");
  ASSERT_FALSE(reader.ok());
  EXPECT_EQ(read_problem_of(reader.error()), ReadProblem::kNotMcap);
  EXPECT_NE(reader.error().message.find("bad.mcap"), std::string::npos);
  EXPECT_FALSE(Reader::from_bytes({}).ok());
  EXPECT_EQ(read_problem_of(Reader::from_bytes({0x89, 'M'}).error()), ReadProblem::kNotMcap);
}

TEST(Corruption, GarbageLengthsAreTruncatedOrBadRecord) {
  Sample s = sample(Compression::kZstd);
  {
    auto bytes = cut_after_chunk(s, 6);
    const std::uint64_t at = s.chunks[3].chunk_start_offset + 1;
    for (int i = 0; i < 8; ++i) bytes[at + static_cast<std::uint64_t>(i)] = 0xEE;  // a length past the end
    auto reader = Reader::from_bytes(bytes);
    ASSERT_TRUE(reader.ok());
    ASSERT_TRUE(reader->info().damage_problem);
    EXPECT_EQ(*reader->info().damage_problem, ReadProblem::kTruncated);
    EXPECT_EQ(reader->info().statistics.chunk_count, 3u);
    EXPECT_EQ(read_all(*reader).messages, messages_before_chunk(s, 3));
  }
  {
    auto bytes = cut_after_chunk(s, 6);
    const std::uint64_t at = s.chunks[3].chunk_start_offset + 1;
    bytes[at] = 5;  // a chunk too short for its own fields
    for (int i = 1; i < 8; ++i) bytes[at + static_cast<std::uint64_t>(i)] = 0;
    auto reader = Reader::from_bytes(bytes);
    ASSERT_TRUE(reader.ok());
    ASSERT_TRUE(reader->info().damage_problem);
    EXPECT_EQ(*reader->info().damage_problem, ReadProblem::kBadRecord);
    EXPECT_EQ(reader->info().readable_bytes, s.chunks[3].chunk_start_offset);
  }
  {
    // An uncompressed size beyond the limits: refused before anything is allocated.
    auto bytes = cut_after_chunk(s, 6);
    const std::uint64_t at = s.chunks[2].chunk_start_offset + 9 + 16;
    for (int i = 0; i < 8; ++i) bytes[at + static_cast<std::uint64_t>(i)] = 0x7F;
    auto reader = Reader::from_bytes(bytes);
    ASSERT_TRUE(reader.ok());
    EXPECT_EQ(*reader->info().damage_problem, ReadProblem::kBadRecord);
    EXPECT_EQ(reader->info().statistics.chunk_count, 2u);
  }
  {
    // Zeros where a record should start (a file system that extended the file before the crash).
    auto bytes = cut_after_chunk(s, 6);
    bytes.resize(bytes.size() + 4096, 0);
    auto reader = Reader::from_bytes(bytes);
    ASSERT_TRUE(reader.ok());
    EXPECT_EQ(*reader->info().damage_problem, ReadProblem::kBadRecord);
    EXPECT_EQ(reader->info().statistics.chunk_count, 7u);
  }
}

TEST(Corruption, UnknownCompressionAndFailedDecompression) {
  Sample s = sample(Compression::kZstd);
  {
    auto bytes = cut_after_chunk(s, 6);
    const std::uint64_t name_at = s.chunks[2].chunk_start_offset + 9 + 8 + 8 + 8 + 4 + 4;
    ASSERT_EQ(std::string(bytes.begin() + static_cast<std::ptrdiff_t>(name_at), bytes.begin() + static_cast<std::ptrdiff_t>(name_at) + 4), "zstd");
    bytes[name_at + 3] = 'x';
    auto reader = Reader::from_bytes(bytes);
    ASSERT_TRUE(reader.ok());
    EXPECT_EQ(*reader->info().damage_problem, ReadProblem::kUnknownCompression);
    EXPECT_NE(reader->info().damage->message.find("zstx"), std::string::npos);
  }
  {
    auto bytes = cut_after_chunk(s, 6);
    const std::uint64_t records_at = chunk_records_offset(bytes, s.chunks[2]);
    for (int i = 0; i < 16; ++i) bytes[records_at + static_cast<std::uint64_t>(i)] = 0;  // no zstd frame
    auto reader = Reader::from_bytes(bytes);
    ASSERT_TRUE(reader.ok());
    EXPECT_EQ(*reader->info().damage_problem, ReadProblem::kDecompressFailed);
    EXPECT_EQ(reader->info().statistics.chunk_count, 2u);
  }
  {
    Sample l = sample(Compression::kLz4);
    auto bytes = cut_after_chunk(l, 6);
    const std::uint64_t records_at = chunk_records_offset(bytes, l.chunks[2]);
    for (int i = 0; i < 16; ++i) bytes[records_at + static_cast<std::uint64_t>(i)] ^= 0x5A;
    auto reader = Reader::from_bytes(bytes);
    ASSERT_TRUE(reader.ok());
    EXPECT_EQ(*reader->info().damage_problem, ReadProblem::kDecompressFailed);
  }
}

TEST(Corruption, RandomDamageNeverCrashesAndKeepsTheReaderConsistent) {
  for (const Compression c : {Compression::kZstd, Compression::kLz4, Compression::kNone}) {
    Sample s = sample(c, 300);
    std::mt19937 rng(static_cast<std::uint32_t>(c) + 3);
    for (int trial = 0; trial < 300; ++trial) {
      auto bytes = s.bytes;
      const int flips = 1 + trial % 8;
      for (int f = 0; f < flips; ++f) {
        bytes[std::uniform_int_distribution<std::size_t>(8, bytes.size() - 1)(rng)] =
            static_cast<std::uint8_t>(rng());
      }
      auto reader = Reader::from_bytes(bytes);
      ASSERT_TRUE(reader.ok());
      const FileInfo& info = reader->info();
      EXPECT_EQ(info.damage.has_value(), info.damage_problem.has_value());
      EXPECT_LE(info.readable_bytes, bytes.size());
      std::size_t delivered = 0;
      const auto status = reader->for_each_message([&](const Channel& ch, const Message& m) {
        EXPECT_EQ(ch.id, m.channel_id);
        ++delivered;
        return true;
      });
      if (!status.ok()) {
        EXPECT_TRUE(read_problem_of(status.error())) << status.error().message;
      } else if (!info.has_summary) {
        EXPECT_EQ(delivered, info.statistics.message_count);
      }
    }
  }
}

}  // namespace
}  // namespace pogo::mcap::test
