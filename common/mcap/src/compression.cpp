#include "compression.hpp"

#include <lz4frame.h>
#include <zstd.h>

#include <cstring>

namespace pogo::mcap::detail {

struct Compressor::Contexts {
  ZSTD_CCtx* zstd = nullptr;
  ~Contexts() { ZSTD_freeCCtx(zstd); }
};

namespace {

struct ZstdDctxFree {
  void operator()(ZSTD_DCtx* d) const { ZSTD_freeDCtx(d); }
};

}  // namespace

Compressor::Compressor(Compression kind, int zstd_level)
    : kind_(kind), zstd_level_(zstd_level), contexts_(std::make_unique<Contexts>()) {}

Compressor::~Compressor() = default;

std::optional<std::string> Compressor::compress(std::span<const std::uint8_t> in, std::vector<std::uint8_t>& out) {
  switch (kind_) {
    case Compression::kNone:
      out.assign(in.begin(), in.end());
      return std::nullopt;
    case Compression::kZstd: {
      if (contexts_->zstd == nullptr) contexts_->zstd = ZSTD_createCCtx();
      if (contexts_->zstd == nullptr) return "zstd: cannot create a compression context";
      out.resize(ZSTD_compressBound(in.size()));
      const std::size_t n =
          ZSTD_compressCCtx(contexts_->zstd, out.data(), out.size(), in.data(), in.size(), zstd_level_);
      if (ZSTD_isError(n)) return std::string("zstd: ") + ZSTD_getErrorName(n);
      out.resize(n);
      return std::nullopt;
    }
    case Compression::kLz4: {
      LZ4F_preferences_t prefs;
      std::memset(&prefs, 0, sizeof prefs);
      prefs.frameInfo.contentSize = in.size();
      prefs.frameInfo.blockSizeID = LZ4F_max4MB;
      out.resize(LZ4F_compressFrameBound(in.size(), &prefs));
      const std::size_t n =
          LZ4F_compressFrame(out.data(), out.size(), in.data(), in.size(), &prefs);
      if (LZ4F_isError(n)) return std::string("lz4: ") + LZ4F_getErrorName(n);
      out.resize(n);
      return std::nullopt;
    }
  }
  return "unknown compression";
}

std::optional<std::uint64_t> max_uncompressed_size(const std::string& compression, std::uint64_t compressed_bytes) {
  if (compression.empty()) return compressed_bytes;
  // zstd: an RLE block of up to 128 KiB costs 4 bytes (block header + byte), and a frame needs a few more.
  constexpr std::uint64_t kZstdRatio = (128 * 1024) / 4 + 1;
  // lz4: one match byte carries at most 255 more bytes of output.
  constexpr std::uint64_t kLz4Ratio = 256;
  const std::uint64_t cap = std::uint64_t{1} << 40;  // far beyond any limit, keeps the product in range
  const std::uint64_t n = compressed_bytes < cap ? compressed_bytes : cap;
  if (compression == "zstd") return n * kZstdRatio;
  if (compression == "lz4") return n * kLz4Ratio + 64;
  return std::nullopt;
}

DecompressResult decompress(const std::string& compression, std::span<const std::uint8_t> in,
                            std::uint64_t uncompressed_size, std::vector<std::uint8_t>& out, std::string& why) {
  if (!compression.empty() && compression != "zstd" && compression != "lz4") {
    why = "unknown compression '" + compression + "'";
    return DecompressResult::kUnknownCompression;
  }
  if (compression == "zstd") {
    // The first frame may not state more than the whole chunk (checked before allocating; a chunk may
    // hold several frames).
    const unsigned long long stated = ZSTD_getFrameContentSize(in.data(), in.size());
    if (stated == ZSTD_CONTENTSIZE_ERROR || (stated != ZSTD_CONTENTSIZE_UNKNOWN && stated > uncompressed_size)) {
      why = "zstd frame header does not match the chunk's uncompressed size";
      return DecompressResult::kFailed;
    }
  }
  out.resize(static_cast<std::size_t>(uncompressed_size));
  if (compression.empty()) {
    if (in.size() != uncompressed_size) {
      why = "uncompressed chunk of " + std::to_string(in.size()) + " bytes declares " +
            std::to_string(uncompressed_size);
      return DecompressResult::kFailed;
    }
    if (!in.empty()) std::memcpy(out.data(), in.data(), in.size());
    return DecompressResult::kOk;
  }
  if (compression == "zstd") {
    thread_local std::unique_ptr<ZSTD_DCtx, ZstdDctxFree> context(ZSTD_createDCtx());
    ZSTD_DCtx* dctx = context.get();
    if (dctx == nullptr) {
      why = "zstd: cannot create a decompression context";
      return DecompressResult::kFailed;
    }
    const std::size_t n = ZSTD_decompressDCtx(dctx, out.data(), out.size(), in.data(), in.size());
    if (ZSTD_isError(n)) {
      why = std::string("zstd: ") + ZSTD_getErrorName(n);
      return DecompressResult::kFailed;
    }
    if (n != uncompressed_size) {
      why = "zstd gave " + std::to_string(n) + " bytes, the chunk declares " + std::to_string(uncompressed_size);
      return DecompressResult::kFailed;
    }
    return DecompressResult::kOk;
  }
  if (compression == "lz4") {
    LZ4F_dctx* dctx = nullptr;
    if (LZ4F_isError(LZ4F_createDecompressionContext(&dctx, LZ4F_VERSION))) {
      why = "lz4: cannot create a decompression context";
      return DecompressResult::kFailed;
    }
    std::size_t in_pos = 0;
    std::size_t out_pos = 0;
    std::size_t hint = 1;
    while (hint != 0 && in_pos < in.size()) {
      std::size_t in_n = in.size() - in_pos;
      std::size_t out_n = out.size() - out_pos;
      hint = LZ4F_decompress(dctx, out.data() + out_pos, &out_n, in.data() + in_pos, &in_n, nullptr);
      if (LZ4F_isError(hint)) {
        why = std::string("lz4: ") + LZ4F_getErrorName(hint);
        LZ4F_freeDecompressionContext(dctx);
        return DecompressResult::kFailed;
      }
      in_pos += in_n;
      out_pos += out_n;
      if (in_n == 0 && out_n == 0) break;  // no progress: output full or input exhausted mid-frame
    }
    LZ4F_freeDecompressionContext(dctx);
    if (hint != 0 || out_pos != uncompressed_size) {
      why = hint != 0 ? "lz4: frame incomplete or larger than declared"
                      : "lz4 gave " + std::to_string(out_pos) + " bytes, the chunk declares " +
                            std::to_string(uncompressed_size);
      return DecompressResult::kFailed;
    }
    return DecompressResult::kOk;
  }
  return DecompressResult::kFailed;
}

}  // namespace pogo::mcap::detail
