#include "pogo/recorder/params.hpp"

#include <cmath>
#include <stdexcept>

namespace pogo::recorder {

namespace {
// Far beyond any use, small enough that byte counts stay exact in the double the YAML loader returns.
constexpr double kMaxBytes = 1e15;
constexpr double kMaxSeconds = 1e7;
}  // namespace

mcap::Compression parse_compression(const std::string& name) {
  if (name == "zstd") return mcap::Compression::kZstd;
  if (name == "lz4") return mcap::Compression::kLz4;
  if (name == "none") return mcap::Compression::kNone;
  throw std::invalid_argument("compression must be one of zstd, lz4, none, got '" + name + "'");
}

void RecordingParams::validate() const {
  // A chunk below 1 KiB would be all index; one above 1 GiB would have to sit in memory whole.
  if (chunk_size_bytes < 1024 || chunk_size_bytes > (1ull << 30)) {
    throw std::invalid_argument("chunk_size_bytes must be within [1024, 1073741824]");
  }
  if (!(chunk_duration_s > 0.0) || chunk_duration_s > 60.0) {
    throw std::invalid_argument("chunk_duration_s must be within (0, 60]");
  }
  if (split_size_bytes != 0 && split_size_bytes < chunk_size_bytes) {
    throw std::invalid_argument("split_size_bytes must be 0 (never) or at least chunk_size_bytes");
  }
  if (!std::isfinite(split_duration_s) || split_duration_s < 0.0 ||
      (split_duration_s > 0.0 && split_duration_s < chunk_duration_s)) {
    throw std::invalid_argument("split_duration_s must be 0 (never) or at least chunk_duration_s");
  }
  for (const auto& p : include) {
    if (p.empty()) throw std::invalid_argument("include: an empty pattern");
  }
  for (const auto& p : exclude) {
    if (p.empty()) throw std::invalid_argument("exclude: an empty pattern");
  }
}

RecordingParams load_recording_params(config::Section s) {
  RecordingParams p;
  try {
    p.compression = parse_compression(s.choice("compression", {"zstd", "lz4", "none"}));
    p.chunk_size_bytes = static_cast<std::uint64_t>(s.in_range("chunk_size_bytes", 1024, 1 << 30));
    p.chunk_duration_s = s.in_range("chunk_duration_s", 1e-3, 60.0);
    p.split_size_bytes = static_cast<std::uint64_t>(s.in_range("split_size_bytes", 0, kMaxBytes));
    p.split_duration_s = s.in_range("split_duration_s", 0, kMaxSeconds);
    p.include = s.words("include");
    p.exclude = s.words("exclude");
    p.metadata_files = s.words("metadata_files");
    s.finish();
    p.validate();
  } catch (const std::invalid_argument& e) {
    // validate()'s messages start with the field they are about.
    const std::string what = e.what();
    const auto space = what.find(' ');
    s.fail(what.substr(0, space), space == std::string::npos ? "invalid" : what.substr(space + 1));
  }
  return p;
}

}  // namespace pogo::recorder
