// Damaged bytes give the documented ReadProblem, deliver everything the damage spares, and never crash.
#include <gtest/gtest.h>

#include <algorithm>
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

std::vector<Written> messages_except_chunk(const Sample& s, std::uint32_t skipped, std::uint32_t last) {
  std::vector<Written> out;
  for (const auto& m : s.rec.messages) {
    if (m.chunk != skipped && m.chunk <= last) out.push_back(m);
  }
  return in_log_time_order(out);
}

std::uint64_t messages_in_chunk(const Sample& s, std::uint32_t n) {
  return static_cast<std::uint64_t>(std::count_if(s.rec.messages.begin(), s.rec.messages.end(),
                                                  [&](const Written& m) { return m.chunk == n; }));
}

/// The scan stepped over chunk `n` of `s`, and only over it.
void expect_skipped_only(const FileInfo& info, const Sample& s, std::size_t n, ReadProblem problem) {
  ASSERT_EQ(info.skipped_chunks.size(), 1u);
  const DamagedChunk& k = info.skipped_chunks[0];
  EXPECT_EQ(k.offset, s.chunks[n].chunk_start_offset);
  EXPECT_EQ(k.length, s.chunks[n].chunk_length);
  EXPECT_EQ(read_problem_of(k.error), problem) << k.error.message;
  ASSERT_TRUE(info.damage_problem);
  EXPECT_EQ(*info.damage_problem, problem);  // the first damage is the skipped chunk's
  EXPECT_FALSE(info.complete);
}

/// Offset of the records field of a Chunk record (after its fixed fields and compression string).
std::uint64_t chunk_records_offset(const std::vector<std::uint8_t>& bytes, const ChunkIndex& c) {
  const std::uint64_t compression_at = c.chunk_start_offset + 9 + 8 + 8 + 8 + 4;
  std::uint32_t len = 0;
  std::memcpy(&len, bytes.data() + compression_at, 4);
  return compression_at + 4 + len + 8;
}

TEST(Corruption, AFlippedByteInAnIndexedChunkLosesThatChunkOnly) {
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
  const auto expected = messages_except_chunk(s, 5, static_cast<std::uint32_t>(s.chunks.size()));
  ASSERT_GT(expected.size(), s.rec.messages.size() - 200);
  EXPECT_EQ(back.messages, expected);
}

TEST(Corruption, DamagedChunksListsEveryDamagedChunkBehindAnIntactSummary) {
  Sample s = sample(Compression::kNone);
  auto bytes = s.bytes;
  for (const std::size_t n : {7u, 2u}) bytes[chunk_records_offset(bytes, s.chunks[n]) + 50] ^= 0x08;
  auto reader = Reader::from_bytes(bytes);
  ASSERT_TRUE(reader.ok());
  ASSERT_TRUE(reader->info().has_summary);
  const auto damaged = reader->damaged_chunks();
  ASSERT_EQ(damaged.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const std::size_t n = i == 0 ? 2 : 7;  // in file order
    EXPECT_EQ(damaged[i].offset, s.chunks[n].chunk_start_offset);
    EXPECT_EQ(damaged[i].length, s.chunks[n].chunk_length);
    EXPECT_EQ(read_problem_of(damaged[i].error), ReadProblem::kBadCrc);
    EXPECT_EQ(damaged[i].indexed_count(), messages_in_chunk(s, static_cast<std::uint32_t>(n)));
  }
  EXPECT_TRUE(Reader::from_bytes(s.bytes)->damaged_chunks().empty());
}

TEST(Corruption, AFlippedByteInAScannedChunkSkipsThatChunk) {
  Sample s = sample(Compression::kNone);
  auto bytes = cut_after_chunk(s, 8);
  bytes[chunk_records_offset(bytes, s.chunks[4]) + 10] ^= 0x80;
  auto reader = Reader::from_bytes(bytes);
  ASSERT_TRUE(reader.ok());
  const FileInfo& info = reader->info();
  expect_skipped_only(info, s, 4, ReadProblem::kBadCrc);
  EXPECT_EQ(info.skipped_chunks[0].indexed_count(), messages_in_chunk(s, 4));  // what was lost, by its message indexes
  EXPECT_EQ(info.statistics.chunk_count, 8u);
  EXPECT_EQ(info.statistics.message_count, messages_except_chunk(s, 4, 8).size());
  ASSERT_TRUE(info.scan_stop);  // the cut at the end
  EXPECT_EQ(read_problem_of(*info.scan_stop), ReadProblem::kTruncated);
  EXPECT_EQ(info.readable_bytes, bytes.size());
  const ReadBack back = read_all(*reader);
  EXPECT_EQ(back.messages, messages_except_chunk(s, 4, 8));
  EXPECT_EQ(read_problem_of(back.status.error()), ReadProblem::kBadCrc);
}

TEST(Corruption, ADamagedChunkInAFileWithoutUsableSummaryIsSkippedAndTheRestIsComplete) {
  Sample s = sample(Compression::kZstd);
  auto bytes = s.bytes;
  bytes[chunk_records_offset(bytes, s.chunks[3]) + 20] ^= 0x04;
  bytes[bytes.size() - 8 - 4] ^= 0x10;  // in the Footer's summary CRC (before the closing magic): not trusted
  auto reader = Reader::from_bytes(bytes);
  ASSERT_TRUE(reader.ok());
  const FileInfo& info = reader->info();
  EXPECT_FALSE(info.has_summary);
  ASSERT_EQ(info.skipped_chunks.size(), 1u);
  EXPECT_EQ(info.skipped_chunks[0].offset, s.chunks[3].chunk_start_offset);
  EXPECT_EQ(info.statistics.chunk_count, s.chunks.size() - 1);
  const auto last = static_cast<std::uint32_t>(s.chunks.size());
  EXPECT_EQ(read_all(*reader).messages, messages_except_chunk(s, 3, last));
}

TEST(Corruption, DamagedFramingAfterAChunkEndsTheScanAtThatChunk) {
  Sample s = sample(Compression::kNone);
  auto bytes = cut_after_chunk(s, 8);
  // The chunk's contents are damaged and its length now leads into the middle of the next record.
  bytes[chunk_records_offset(bytes, s.chunks[4]) + 10] ^= 0x80;
  std::uint64_t length = 0;
  std::memcpy(&length, bytes.data() + s.chunks[4].chunk_start_offset + 1, 8);
  length += 3;
  std::memcpy(bytes.data() + s.chunks[4].chunk_start_offset + 1, &length, 8);
  auto reader = Reader::from_bytes(bytes);
  ASSERT_TRUE(reader.ok());
  const FileInfo& info = reader->info();
  EXPECT_TRUE(info.skipped_chunks.empty());
  ASSERT_TRUE(info.scan_stop);
  EXPECT_EQ(info.readable_bytes, s.chunks[4].chunk_start_offset);
  EXPECT_EQ(info.statistics.chunk_count, 4u);
  EXPECT_EQ(read_all(*reader).messages, messages_before_chunk(s, 4));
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
    expect_skipped_only(reader->info(), s, 2, ReadProblem::kBadRecord);
    EXPECT_EQ(reader->info().statistics.chunk_count, 6u);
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
    expect_skipped_only(reader->info(), s, 2, ReadProblem::kUnknownCompression);
    EXPECT_NE(reader->info().damage->message.find("zstx"), std::string::npos);
  }
  {
    auto bytes = cut_after_chunk(s, 6);
    const std::uint64_t records_at = chunk_records_offset(bytes, s.chunks[2]);
    for (int i = 0; i < 16; ++i) bytes[records_at + static_cast<std::uint64_t>(i)] = 0;  // no zstd frame
    auto reader = Reader::from_bytes(bytes);
    ASSERT_TRUE(reader.ok());
    expect_skipped_only(reader->info(), s, 2, ReadProblem::kDecompressFailed);
    EXPECT_EQ(reader->info().statistics.chunk_count, 6u);
  }
  {
    Sample l = sample(Compression::kLz4);
    auto bytes = cut_after_chunk(l, 6);
    const std::uint64_t records_at = chunk_records_offset(bytes, l.chunks[2]);
    for (int i = 0; i < 16; ++i) bytes[records_at + static_cast<std::uint64_t>(i)] ^= 0x5A;
    auto reader = Reader::from_bytes(bytes);
    ASSERT_TRUE(reader.ok());
    expect_skipped_only(reader->info(), l, 2, ReadProblem::kDecompressFailed);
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
