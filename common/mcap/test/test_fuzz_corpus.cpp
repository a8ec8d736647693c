// The fuzzer's seed inputs in fuzz/corpus/ are small recordings from this writer: whole files in each
// compression, a cut one and a damaged one. Run with POGO_MCAP_WRITE_CORPUS=1 to (re)write them;
// otherwise this checks the checked-in files are what the writer writes today and read as expected.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "mcap_test_support.hpp"

namespace pogo::mcap::test {
namespace {

struct Seed {
  std::string name;
  std::vector<std::uint8_t> bytes;
  bool complete;
};

std::vector<std::uint8_t> small_recording(Compression c, const std::string& path) {
  WriterOptions o;
  o.compression = c;
  o.chunk_size_bytes = 300;
  auto w = Writer::open(path, o);
  EXPECT_TRUE(w.ok());
  const std::uint16_t schema = *w->add_schema("pogo::T", "omgidl", "module pogo { struct T { long x; }; };");
  const std::uint16_t a = *w->add_channel(schema, "pogo/a", "cdr", {{"k", "v"}});
  const std::uint16_t b = *w->add_channel(0, "pogo/b", "json");
  EXPECT_TRUE(w->add_metadata("run", {{"mode", "bounce"}}).ok());
  for (std::uint32_t i = 0; i < 24; ++i) {
    const std::vector<std::uint8_t> data(i % 5 * 7, static_cast<std::uint8_t>(i));
    // Times out of order now and then, so chunks overlap.
    EXPECT_TRUE(w->write(i % 3 == 0 ? b : a, i, 1000 + i * 10 - (i % 4 == 3 ? 25 : 0), 1000 + i * 10, data).ok());
  }
  EXPECT_TRUE(w->close().ok());
  return file_bytes(path);
}

std::vector<Seed> seeds() {
  ScratchDir dir;
  std::vector<Seed> out;
  out.push_back({"zstd.mcap", small_recording(Compression::kZstd, dir.file("z.mcap")), true});
  out.push_back({"lz4.mcap", small_recording(Compression::kLz4, dir.file("l.mcap")), true});
  auto none = small_recording(Compression::kNone, dir.file("n.mcap"));
  out.push_back({"none.mcap", none, true});
  out.push_back({"cut.mcap", {none.begin(), none.begin() + static_cast<std::ptrdiff_t>(none.size() * 2 / 3)}, false});
  auto damaged = none;
  EXPECT_GT(damaged.size(), 1000u);
  if (damaged.size() > 1000) damaged[damaged.size() - 100] ^= 0x10;  // in the summary: its CRC fails
  out.push_back({"damaged.mcap", damaged, false});
  return out;
}

TEST(FuzzCorpus, MatchesTheWriterAndReadsAsExpected) {
  const std::filesystem::path corpus = POGO_MCAP_CORPUS_DIR;
  const bool write = std::getenv("POGO_MCAP_WRITE_CORPUS") != nullptr;
  for (const Seed& s : seeds()) {
    SCOPED_TRACE(s.name);
    EXPECT_LE(s.bytes.size(), 4096u);  // within the fuzzer's -max_len
    const auto path = corpus / s.name;
    if (write) {
      std::filesystem::create_directories(corpus);
      std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(s.bytes.data()),
                                                  static_cast<std::streamsize>(s.bytes.size()));
    }
    EXPECT_EQ(file_bytes(path.string()), s.bytes) << "run with POGO_MCAP_WRITE_CORPUS=1 to rewrite";
    auto r = Reader::from_bytes(s.bytes);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->info().complete, s.complete);
    const ReadBack back = read_all(*r);
    EXPECT_EQ(back.status.ok(), s.complete) << (back.status.ok() ? "" : back.status.error().message);
    if (s.complete) {
      EXPECT_EQ(back.messages.size(), 24u);
    }
  }
}

}  // namespace
}  // namespace pogo::mcap::test
