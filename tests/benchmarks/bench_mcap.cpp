// MCAP writer and reader throughput for 200-byte samples shaped like the graph's CDR samples (stamps
// that advance, doubles that change a little), five topics, the writer's default chunking.
// Run: build/bin/pogo_bench_mcap   (the target is >= 100,000 messages/s written with zstd on one core)
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "pogo/mcap/reader.hpp"
#include "pogo/mcap/writer.hpp"

namespace {

using namespace pogo::mcap;

constexpr std::size_t kSampleBytes = 200;
constexpr std::uint64_t kPeriodNs = 1'000'000'000 / 300;  // five 60 Hz topics

std::string scratch_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("pogo_bench_mcap_" + std::to_string(::getpid()) + "_" + name)).string();
}

/// 1024 distinct samples: a CDR encapsulation header, a vehicle id, two stamps, then doubles that
/// drift slowly, as pose and state samples do.
const std::vector<std::vector<std::uint8_t>>& samples() {
  static const auto all = [] {
    std::vector<std::vector<std::uint8_t>> out;
    std::mt19937 rng(3);
    std::normal_distribution<double> step(0.0, 1e-3);
    std::vector<double> values(22, 0.25);
    for (std::size_t i = 0; i < 1024; ++i) {
      std::vector<std::uint8_t> s(kSampleBytes, 0);
      s[1] = 0x01;  // CDR little-endian
      const std::uint32_t vehicle = 1;
      const std::uint64_t stamp = 1'700'000'000'000'000'000ull + i * kPeriodNs;
      std::memcpy(&s[4], &vehicle, 4);
      std::memcpy(&s[8], &stamp, 8);
      std::memcpy(&s[16], &stamp, 8);
      for (std::size_t k = 0; k < values.size(); ++k) {
        values[k] += step(rng);
        std::memcpy(&s[24 + 8 * k], &values[k], 8);
      }
      out.push_back(std::move(s));
    }
    return out;
  }();
  return all;
}

const char* kTopics[] = {"pogo/mocap/pose", "pogo/state", "pogo/command", "pogo/emulator/truth", "pogo/status"};

struct Channels {
  std::uint16_t ids[5];
};

Channels add_channels(Writer& w) {
  Channels c{};
  const std::uint16_t schema = *w.add_schema("pogo::msg::Sample", "omgidl", "module pogo { module msg { struct Sample { double v[22]; }; }; };");
  for (int i = 0; i < 5; ++i) c.ids[i] = *w.add_channel(schema, kTopics[i], "cdr");
  return c;
}

void write_messages(benchmark::State& state, Compression compression) {
  const std::string path = scratch_path("write.mcap");
  WriterOptions o;
  o.compression = compression;
  auto opened = Writer::open(path, o);
  if (!opened) {
    state.SkipWithError(opened.error().message.c_str());
    return;
  }
  Writer w = std::move(opened).value();
  const Channels ch = add_channels(w);
  const auto& s = samples();
  std::uint64_t i = 0;
  for (auto _ : state) {
    const std::uint64_t t = 1'700'000'000'000'000'000ull + i * kPeriodNs;
    if (!w.write(ch.ids[i % 5], static_cast<std::uint32_t>(i), t, t, s[i % s.size()])) {
      state.SkipWithError("write failed");
      break;
    }
    ++i;
  }
  (void)w.close();
  state.SetItemsProcessed(static_cast<std::int64_t>(i));
  state.SetBytesProcessed(static_cast<std::int64_t>(i * kSampleBytes));
  if (i > 0) state.counters["file_bytes_per_msg"] = static_cast<double>(w.bytes_written()) / static_cast<double>(i);
  std::filesystem::remove(path);
}

void BM_WriteZstd(benchmark::State& state) { write_messages(state, Compression::kZstd); }
void BM_WriteLz4(benchmark::State& state) { write_messages(state, Compression::kLz4); }
void BM_WriteNone(benchmark::State& state) { write_messages(state, Compression::kNone); }

constexpr std::uint64_t kReadMessages = 200'000;

/// A 200,000-message recording in each compression, written once.
const std::string& recording(Compression compression) {
  static std::map<Compression, std::string> paths;
  auto it = paths.find(compression);
  if (it != paths.end()) return it->second;
  const std::string path = scratch_path(std::string("read_") + (compression == Compression::kNone ? "none" : compression_name(compression)) + ".mcap");
  WriterOptions o;
  o.compression = compression;
  auto w = Writer::open(path, o);
  const Channels ch = add_channels(*w);
  const auto& s = samples();
  for (std::uint64_t i = 0; i < kReadMessages; ++i) {
    const std::uint64_t t = 1'700'000'000'000'000'000ull + i * kPeriodNs;
    (void)w->write(ch.ids[i % 5], static_cast<std::uint32_t>(i), t, t, s[i % s.size()]);
  }
  (void)w->close();
  return paths.emplace(compression, path).first->second;
}

void read_messages(benchmark::State& state, Compression compression) {
  const std::string& path = recording(compression);
  std::uint64_t delivered = 0;
  std::uint64_t sum = 0;
  for (auto _ : state) {
    auto r = Reader::open(path);
    if (!r) {
      state.SkipWithError(r.error().message.c_str());
      break;
    }
    const auto status = r->for_each_message([&](const Channel&, const Message& m) {
      sum += m.data[100];
      ++delivered;
      return true;
    });
    if (!status) {
      state.SkipWithError(status.error().message.c_str());
      break;
    }
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(static_cast<std::int64_t>(delivered));
  state.SetBytesProcessed(static_cast<std::int64_t>(delivered * kSampleBytes));
}

void BM_ReadZstd(benchmark::State& state) { read_messages(state, Compression::kZstd); }
void BM_ReadLz4(benchmark::State& state) { read_messages(state, Compression::kLz4); }
void BM_ReadNone(benchmark::State& state) { read_messages(state, Compression::kNone); }

}  // namespace

BENCHMARK(BM_WriteZstd);
BENCHMARK(BM_WriteLz4);
BENCHMARK(BM_WriteNone);
BENCHMARK(BM_ReadZstd)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadLz4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadNone)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  for (const Compression c : {Compression::kZstd, Compression::kLz4, Compression::kNone}) {
    std::error_code ec;
    std::filesystem::remove(scratch_path(std::string("read_") + (c == Compression::kNone ? "none" : compression_name(c)) + ".mcap"), ec);
  }
  return 0;
}
