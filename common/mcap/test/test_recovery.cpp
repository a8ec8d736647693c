// A recording cut anywhere: every message of every chunk that ends before the cut comes back, nothing
// crashes, and the damage says kTruncated.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "mcap_test_support.hpp"

namespace pogo::mcap::test {
namespace {

class Recovery : public ::testing::TestWithParam<Compression> {};

TEST_P(Recovery, AFileCutAtAnyPointGivesBackEveryCompleteChunk) {
  ScratchDir dir;
  RecordingSpec spec;
  spec.options.compression = GetParam();
  spec.options.chunk_size_bytes = 8 * 1024;
  spec.messages = 2000;
  spec.jitter_ns = 3'000'000;
  const std::string path = dir.file("whole.mcap");
  const Recording rec = write_recording(path, spec);
  const auto bytes = file_bytes(path);
  auto whole = Reader::open(path);
  ASSERT_TRUE(whole.ok());
  const auto chunks = whole->info().chunk_indexes;
  ASSERT_GT(chunks.size(), 30u);

  std::set<std::uint64_t> cuts;
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<std::uint64_t> anywhere(0, bytes.size() - 1);
  for (int i = 0; i < 400; ++i) cuts.insert(anywhere(rng));
  for (const auto& c : chunks) {
    for (const std::uint64_t at : {c.chunk_start_offset, c.chunk_start_offset + c.chunk_length,
                                   c.chunk_start_offset + c.chunk_length + c.message_index_length}) {
      cuts.insert(at - 1);
      cuts.insert(at);
      cuts.insert(at + 1);
    }
  }
  for (std::uint64_t k = 1; k <= 40; ++k) cuts.insert(bytes.size() - k);  // in the summary and footer
  for (std::uint64_t k = 0; k <= 20; ++k) cuts.insert(k);                 // in the magic and the header

  for (const std::uint64_t cut : cuts) {
    SCOPED_TRACE("cut at " + std::to_string(cut) + " of " + std::to_string(bytes.size()));
    auto reader = Reader::from_bytes({bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(cut)});
    if (cut < kMagic.size()) {
      ASSERT_FALSE(reader.ok());
      EXPECT_EQ(read_problem_of(reader.error()), ReadProblem::kNotMcap);
      continue;
    }
    ASSERT_TRUE(reader.ok()) << reader.error().message;
    const FileInfo& info = reader->info();
    EXPECT_FALSE(info.has_summary);
    EXPECT_FALSE(info.complete);
    ASSERT_TRUE(info.damage);
    ASSERT_TRUE(info.damage_problem);
    EXPECT_EQ(*info.damage_problem, ReadProblem::kTruncated) << info.damage->message;
    EXPECT_EQ(read_problem_of(*info.damage), ReadProblem::kTruncated);
    EXPECT_LE(info.readable_bytes, cut);

    std::vector<Written> expected;
    std::uint32_t complete_chunks = 0;
    for (const auto& c : chunks) complete_chunks += c.chunk_start_offset + c.chunk_length <= cut ? 1 : 0;
    for (const auto& m : rec.messages) {
      if (m.chunk < complete_chunks) expected.push_back(m);
    }
    EXPECT_EQ(info.statistics.chunk_count, complete_chunks);
    EXPECT_EQ(info.statistics.message_count, expected.size());
    const ReadBack back = read_all(*reader);
    ASSERT_FALSE(back.status.ok());
    EXPECT_EQ(read_problem_of(back.status.error()), ReadProblem::kTruncated);
    ASSERT_EQ(back.messages, in_log_time_order(expected));
    for (const auto& m : expected) EXPECT_TRUE(info.channels.contains(m.channel_id));
    if (cut >= chunks.front().chunk_start_offset) {
      // The first Metadata record sits between the Header and the first chunk.
      ASSERT_FALSE(info.metadata.empty());
      EXPECT_EQ(info.metadata[0].name, "run");
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Compressions, Recovery, ::testing::Values(Compression::kZstd, Compression::kLz4, Compression::kNone),
                         [](const auto& p) { return std::string(p.param == Compression::kNone ? "none" : compression_name(p.param)); });

TEST(Recovery, ADamagedSummaryFallsBackToTheScanAndSaysSo) {
  ScratchDir dir;
  RecordingSpec spec;
  spec.options.chunk_size_bytes = 8 * 1024;
  spec.messages = 500;
  const std::string path = dir.file("summary.mcap");
  const Recording rec = write_recording(path, spec);
  auto bytes = file_bytes(path);
  auto whole = Reader::from_bytes(bytes);
  ASSERT_TRUE(whole.ok());
  // A byte of the Statistics record, well inside the CRC-covered summary.
  const std::uint64_t last_chunk_end = whole->info().chunk_indexes.back().chunk_start_offset +
                                       whole->info().chunk_indexes.back().chunk_length +
                                       whole->info().chunk_indexes.back().message_index_length;
  bytes[last_chunk_end + 13 + 40] ^= 0x40;  // past DataEnd (13 bytes), inside the first Schema
  auto reader = Reader::from_bytes(bytes);
  ASSERT_TRUE(reader.ok());
  const FileInfo& info = reader->info();
  EXPECT_FALSE(info.has_summary);
  ASSERT_TRUE(info.summary_problem);
  EXPECT_EQ(read_problem_of(*info.summary_problem), ReadProblem::kBadCrc);
  ASSERT_TRUE(info.damage_problem);
  EXPECT_EQ(*info.damage_problem, ReadProblem::kBadCrc);
  EXPECT_EQ(info.readable_bytes, last_chunk_end + 13);
  EXPECT_EQ(info.statistics.message_count, 500u);
  EXPECT_EQ(info.metadata.size(), 2u);
  const ReadBack back = read_all(*reader);
  EXPECT_EQ(back.messages, in_log_time_order(rec.messages));
  EXPECT_EQ(read_problem_of(back.status.error()), ReadProblem::kBadCrc);
}

TEST(Recovery, AFileWithoutASummaryIsScannedAndComplete) {
  // The smallest valid file of the specification: Header, Footer with no summary.
  std::vector<std::uint8_t> bytes(8 + 17 + 29 + 8, 0);
  std::copy(kMagic.begin(), kMagic.end(), bytes.begin());
  bytes[8] = 0x01;  // Header: length 8, two empty strings
  bytes[9] = 8;
  bytes[25] = 0x02;  // Footer: length 20, all zero (no summary, no CRC)
  bytes[26] = 20;
  std::copy(kMagic.begin(), kMagic.end(), bytes.end() - 8);
  auto reader = Reader::from_bytes(bytes);
  ASSERT_TRUE(reader.ok());
  EXPECT_FALSE(reader->info().has_summary);
  EXPECT_TRUE(reader->info().complete);
  EXPECT_FALSE(reader->info().damage);
  ASSERT_TRUE(reader->info().summary_problem);
  EXPECT_EQ(read_problem_of(*reader->info().summary_problem), ReadProblem::kNoSummary);
  EXPECT_TRUE(read_all(*reader).status.ok());
}

}  // namespace
}  // namespace pogo::mcap::test
