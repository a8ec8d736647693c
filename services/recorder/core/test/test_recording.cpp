#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "pogo/mcap/reader.hpp"
#include "pogo/recorder/params.hpp"
#include "pogo/recorder/recording.hpp"
#include "pogo/recorder/topic_filter.hpp"
#include "pogo/test_support/temp_dir.hpp"

namespace pogo::recorder {
namespace {

namespace fs = std::filesystem;

using pogo::test_support::TempDir;

std::optional<std::string_view> known_schemas(std::string_view type) {
  if (type == "pogo::msg::A") return std::string_view("module pogo { module msg { struct A { long x; }; }; };");
  return std::nullopt;
}

std::vector<std::uint8_t> payload(std::uint8_t tag, std::size_t n = 32) {
  std::vector<std::uint8_t> b(n, tag);
  b[0] = 0;
  b[1] = 1;  // CDR little endian
  return b;
}

struct Read {
  std::vector<std::string> topics;
  std::vector<std::uint32_t> sequences;
  std::vector<std::uint64_t> log_ns;
  std::vector<std::uint64_t> publish_ns;
  std::vector<std::vector<std::uint8_t>> data;
};

Read read_all(const fs::path& file) {
  auto r = mcap::Reader::open(file.string());
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  Read out;
  if (!r) return out;
  EXPECT_TRUE(r->info().complete);
  const auto s = r->for_each_message([&](const mcap::Channel& c, const mcap::Message& m) {
    out.topics.push_back(c.topic);
    out.sequences.push_back(m.sequence);
    out.log_ns.push_back(m.log_time_ns);
    out.publish_ns.push_back(m.publish_time_ns);
    out.data.emplace_back(m.data.begin(), m.data.end());
    return true;
  });
  EXPECT_TRUE(s.ok());
  return out;
}

TEST(TopicFilter, IncludeAndExcludeGlobs) {
  const TopicFilter all({}, {});
  EXPECT_TRUE(all.matches("pogo/mocap/pose"));
  const TopicFilter some({"pogo/*"}, {"pogo/emulator/*", "pogo/status"});
  EXPECT_TRUE(some.matches("pogo/mocap/pose"));  // '*' crosses '/'
  EXPECT_FALSE(some.matches("pogo/emulator/truth"));
  EXPECT_FALSE(some.matches("pogo/status"));
  EXPECT_FALSE(some.matches("other/topic"));
  EXPECT_THROW(TopicFilter({""}, {}), std::invalid_argument);
}

TEST(RecordingParams, LoaderNamesTheBadKey) {
  const std::string good =
      "recorder:\n  compression: zstd\n  chunk_size_bytes: 4194304\n  chunk_duration_s: 1.0\n"
      "  split_size_bytes: 0\n  split_duration_s: 0\n  include: []\n  exclude: [pogo/status]\n  metadata_files: []\n";
  auto file = config::ParamFile::from_string(good, "rec.yaml");
  const auto p = load_recording_params(file.root().section("recorder"));
  EXPECT_EQ(p.compression, mcap::Compression::kZstd);
  EXPECT_EQ(p.exclude, std::vector<std::string>{"pogo/status"});

  const auto error_of = [](const std::string& yaml) {
    try {
      auto f = config::ParamFile::from_string(yaml, "rec.yaml");
      (void)load_recording_params(f.root().section("recorder"));
    } catch (const config::ParamError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of(good + "  extra: 1\n").find("recorder.extra"), std::string::npos);
  std::string bad = good;
  bad.replace(bad.find("zstd"), 4, "gzip");
  EXPECT_NE(error_of(bad).find("recorder.compression"), std::string::npos);
  bad = good;
  bad.replace(bad.find("split_size_bytes: 0"), 19, "split_size_bytes: 2000");
  EXPECT_NE(error_of(bad).find("split_size_bytes"), std::string::npos);
  bad = good;
  bad.erase(bad.find("  include: []\n"), 14);
  EXPECT_NE(error_of(bad).find("recorder.include"), std::string::npos);
}

TEST(Recording, RecordsTopicsWithSchemasSequencesAndTimes) {
  TempDir dir;
  RecordingParams p;
  p.exclude = {"pogo/status"};
  Recording rec(p, dir.path / "run", known_schemas, {{"pogo.run", {{"software_version", "test"}}}}, "pogo-test");
  ASSERT_TRUE(rec.wants("pogo/a"));
  ASSERT_FALSE(rec.wants("pogo/status"));
  for (int i = 0; i < 100; ++i) {
    ASSERT_TRUE(rec.record("pogo/a", "pogo::msg::A", payload(static_cast<std::uint8_t>(i)), 1000 + i, 2000 + 10 * i).ok());
    ASSERT_TRUE(rec.record("pogo/b", "pogo::msg::Unknown", payload(7), -5, 2005 + 10 * i).ok());
  }
  ASSERT_TRUE(rec.close().ok());
  ASSERT_TRUE(rec.close().ok());  // idempotent
  ASSERT_EQ(rec.files().size(), 1u);
  EXPECT_EQ(rec.files()[0], dir.path / "run.mcap");
  EXPECT_EQ(rec.messages(), 200u);
  EXPECT_EQ(rec.schemaless_samples(), 100u);
  EXPECT_EQ(rec.topics().at("pogo/a").messages, 100u);

  auto r = mcap::Reader::open(rec.files()[0].string());
  ASSERT_TRUE(r.ok());
  const auto& info = r->info();
  EXPECT_TRUE(info.has_summary);
  ASSERT_EQ(info.schemas.size(), 1u);
  EXPECT_EQ(info.schemas.begin()->second.name, "pogo::msg::A");
  EXPECT_EQ(info.schemas.begin()->second.encoding, "omgidl");
  ASSERT_EQ(info.channels.size(), 2u);
  for (const auto& [id, c] : info.channels) {
    EXPECT_EQ(c.message_encoding, "cdr");
    EXPECT_EQ(c.schema_id == 0, c.topic == "pogo/b");
  }
  ASSERT_EQ(info.metadata.size(), 1u);
  EXPECT_EQ(info.metadata[0].metadata.at("software_version"), "test");

  const Read got = read_all(rec.files()[0]);
  ASSERT_EQ(got.topics.size(), 200u);
  for (std::size_t k = 0; k < 200; ++k) {
    const std::size_t i = k / 2;
    EXPECT_EQ(got.topics[k], k % 2 == 0 ? "pogo/a" : "pogo/b");
    EXPECT_EQ(got.sequences[k], i);
    EXPECT_EQ(got.log_ns[k], 2000 + 10 * i + (k % 2) * 5);
    EXPECT_EQ(got.publish_ns[k], k % 2 == 0 ? 1000 + i : 0u);  // negative clamps to 0
    EXPECT_EQ(got.data[k], k % 2 == 0 ? payload(static_cast<std::uint8_t>(i)) : payload(7));
  }
}

TEST(Recording, SplitsByDurationIntoCompleteFilesWithContinuousSequences) {
  TempDir dir;
  RecordingParams p;
  p.chunk_duration_s = 0.1;
  p.split_duration_s = 1.0;
  Recording rec(p, dir.path / "run", known_schemas, {{"pogo.run", {{"k", "v"}}}}, "pogo-test");
  const std::int64_t t0 = 1'700'000'000'000'000'000;
  for (int i = 0; i < 35; ++i) {  // 3.4 s at 10 Hz: files of [0, 1), [1, 2), [2, 3), [3, 3.4]
    ASSERT_TRUE(rec.record("pogo/a", "pogo::msg::A", payload(1), t0, t0 + std::int64_t{i} * 100'000'000).ok());
  }
  ASSERT_TRUE(rec.close().ok());
  ASSERT_EQ(rec.files().size(), 4u);
  std::uint32_t next_seq = 0;
  for (std::size_t f = 0; f < 4; ++f) {
    EXPECT_EQ(rec.files()[f], dir.path / ("run_" + std::to_string(f) + ".mcap"));
    auto r = mcap::Reader::open(rec.files()[f].string());
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->info().metadata.size(), 1u);
    EXPECT_EQ(r->info().schemas.size(), 1u);
    const Read got = read_all(rec.files()[f]);
    EXPECT_EQ(got.topics.size(), f < 3 ? 10u : 5u);
    for (auto s : got.sequences) EXPECT_EQ(s, next_seq++);
  }
}

TEST(Recording, SplitsBySize) {
  TempDir dir;
  RecordingParams p;
  p.compression = mcap::Compression::kNone;
  p.chunk_size_bytes = 4096;
  p.split_size_bytes = 16384;
  Recording rec(p, dir.path / "big", known_schemas, {}, "pogo-test");
  for (int i = 0; i < 400; ++i) {
    ASSERT_TRUE(rec.record("pogo/a", "pogo::msg::A", payload(2, 200), i, i).ok());
  }
  ASSERT_TRUE(rec.close().ok());
  ASSERT_GE(rec.files().size(), 4u);
  std::size_t total = 0;
  for (const auto& f : rec.files()) {
    // One chunk of slack: the split happens at the first message past the limit.
    EXPECT_LT(fs::file_size(f), p.split_size_bytes + 2 * p.chunk_size_bytes);
    total += read_all(f).topics.size();
  }
  EXPECT_EQ(total, 400u);
}

TEST(Recording, TickClosesOldChunksSoAKilledRecorderLosesAtMostThatMuch) {
  TempDir dir;
  RecordingParams p;
  p.chunk_duration_s = 1.0;
  Recording rec(p, dir.path / "run", known_schemas, {}, "pogo-test");
  ASSERT_TRUE(rec.record("pogo/a", "pogo::msg::A", payload(3), 0, 1'000'000'000).ok());
  ASSERT_TRUE(rec.tick(1'500'000'000).ok());  // younger than a second: still open
  auto r = mcap::Reader::open(rec.files()[0].string());
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->info().statistics.message_count, 0u);
  ASSERT_TRUE(rec.tick(2'000'000'001).ok());
  r = mcap::Reader::open(rec.files()[0].string());  // as a SIGKILL would leave it: no summary
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r->info().has_summary);
  EXPECT_EQ(r->info().statistics.message_count, 1u);
  ASSERT_TRUE(rec.close().ok());
}

TEST(Recording, FullDiskIsAnErrorNotAShortFile) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  RecordingParams p;
  p.chunk_size_bytes = 1024;
  // /dev/full accepts open() and fails every write with ENOSPC; the base gets ".mcap" appended, so a
  // symlink named like the file points there.
  TempDir dir;
  fs::create_symlink("/dev/full", dir.path / "full.mcap");
  EXPECT_THROW(Recording(p, dir.path / "full", known_schemas, {}, "pogo-test"), std::runtime_error);
}

TEST(Recording, RecordAfterCloseIsRefused) {
  TempDir dir;
  Recording rec(RecordingParams{}, dir.path / "run", known_schemas, {}, "pogo-test");
  ASSERT_TRUE(rec.close().ok());
  const auto s = rec.record("pogo/a", "pogo::msg::A", payload(1), 0, 0);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, proto::Errc::kClosed);
}

}  // namespace
}  // namespace pogo::recorder
