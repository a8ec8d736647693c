#pragma once
// Chunk compression: zstd (one frame) and lz4 (the LZ4 frame format, as the specification requires).
// The contexts are kept between chunks, which matters at one chunk per second.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "pogo/mcap/writer.hpp"

namespace pogo::mcap::detail {

class Compressor {
 public:
  Compressor(Compression kind, int zstd_level);
  ~Compressor();
  Compressor(const Compressor&) = delete;
  Compressor& operator=(const Compressor&) = delete;

  /// Compresses `in` into `out` (replacing its contents); an error message on failure.
  std::optional<std::string> compress(std::span<const std::uint8_t> in, std::vector<std::uint8_t>& out);

 private:
  struct Contexts;
  Compression kind_;
  int zstd_level_;
  std::unique_ptr<Contexts> contexts_;
};

enum class DecompressResult { kOk, kUnknownCompression, kFailed };

/// Decompresses `in` compressed with `compression` ("zstd", "lz4", "") into `out`, which must come out
/// exactly `uncompressed_size` bytes long. The caller has checked uncompressed_size against the limits.
DecompressResult decompress(const std::string& compression, std::span<const std::uint8_t> in,
                            std::uint64_t uncompressed_size, std::vector<std::uint8_t>& out, std::string& why);

/// The largest uncompressed size `compressed_bytes` of this algorithm can honestly produce (zstd's and
/// lz4's maximum expansion), so a garbage size field is rejected before anything is allocated;
/// nullopt for an unknown algorithm.
std::optional<std::uint64_t> max_uncompressed_size(const std::string& compression, std::uint64_t compressed_bytes);

}  // namespace pogo::mcap::detail
