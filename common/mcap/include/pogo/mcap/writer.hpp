#pragma once
// An MCAP writer for recordings: messages go into compressed chunks, each followed by its MessageIndex
// records; close() writes DataEnd, the summary (Schemas, Channels, Statistics, ChunkIndexes,
// MetadataIndexes), the SummaryOffsets and the Footer.
//
// Crash safety: the file descriptor is unbuffered. Each closed chunk and its message indexes are handed
// to the kernel with write(2) before the call that closed it returns, so a SIGKILLed recorder leaves a
// file the Reader recovers up to the last closed chunk (pass the caller's clock to close_chunk_if_older
// so quiet topics are not held in memory for long). Nothing is fsync'ed: a power cut can lose what the
// kernel had not yet written back.
//
// Schema and Channel records go into the chunk that holds the channel's first message (as the
// specification's chunked examples do), and again into the summary. A channel that never carries a
// message appears in the summary only. Metadata records go to the data section between chunks.
//
// Pure: no clock reads, no DDS. Any I/O failure (ENOSPC, EIO, ...) is an Errc::kIo error naming the
// path and strerror; after one, every later call returns that error again (the file is not silently short).

#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "pogo/mcap/records.hpp"
#include "pogo/protocols/result.hpp"

namespace pogo::mcap {

enum class Compression { kNone, kZstd, kLz4 };

/// Limits that keep every chunk under the reader's kMaxChunkUncompressedBytes (1 GiB): a larger message
/// or schema is a kOversized error, a larger chunk_size_bytes a kOutOfRange one from open().
inline constexpr std::uint64_t kMaxMessageBytes = std::uint64_t{256} << 20;
inline constexpr std::uint64_t kMaxSchemaBytes = std::uint64_t{64} << 20;
inline constexpr std::uint64_t kMaxChunkSizeBytes = std::uint64_t{256} << 20;

/// "zstd", "lz4" or "" as written in Chunk records.
const char* compression_name(Compression c);

struct WriterOptions {
  Compression compression = Compression::kZstd;
  std::uint64_t chunk_size_bytes = 4 << 20;        ///< close the open chunk when its uncompressed records reach this
  std::uint64_t chunk_duration_ns = 1'000'000'000;  ///< ... or when its messages' log_time span reaches this
  std::string profile;                              ///< Header.profile ("" for DDS data)
  std::string library = "pogodrone";                ///< Header.library
  int zstd_level = 1;  ///< zstd compression level (1 is fast and still compresses CDR samples well)
};

class Writer {
 public:
  /// Creates or truncates `path` and writes the magic and the Header.
  static pogo::proto::Result<Writer> open(const std::string& path, const WriterOptions& options);

  Writer(Writer&&) noexcept;
  Writer& operator=(Writer&&) noexcept;
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;
  /// Closes the file if still open, ignoring errors (callers who care call close()).
  ~Writer();

  /// Returns the new schema id (1, 2, ...).
  pogo::proto::Result<std::uint16_t> add_schema(const std::string& name, const std::string& encoding,
                                                std::string_view data);
  /// `schema_id` 0 means no schema; otherwise it must come from add_schema. Returns the new channel id
  /// (1, 2, ...).
  pogo::proto::Result<std::uint16_t> add_channel(std::uint16_t schema_id, const std::string& topic,
                                                 const std::string& message_encoding,
                                                 const std::map<std::string, std::string>& metadata = {});
  /// Appends one message to the open chunk (log times need not be monotonic); may close the chunk by
  /// size or by log_time span.
  pogo::proto::Status write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                            std::uint64_t publish_time_ns, std::span<const std::uint8_t> data);
  /// Writes a Metadata record to the data section now (indexed in the summary).
  pogo::proto::Status add_metadata(const std::string& name, const std::map<std::string, std::string>& entries);
  /// The caller's clock: closes the open chunk when its earliest message is older than chunk_duration_ns
  /// at `now_ns`, so quiet topics still land in the file within about chunk_duration_ns.
  pogo::proto::Status close_chunk_if_older(std::uint64_t now_ns);
  /// Closes the open chunk now (nothing when none is open).
  pogo::proto::Status flush_chunk();
  /// Last chunk, DataEnd, summary, summary offsets, Footer, magic; closes the descriptor. Idempotent: a
  /// second call returns the first call's result.
  pogo::proto::Status close();

  /// Bytes handed to the kernel so far (the file's size while no write failed).
  std::uint64_t bytes_written() const;
  /// Counts so far; messages of the open chunk are included, chunk_count counts closed chunks.
  const Statistics& statistics() const;
  /// Uncompressed bytes in the open chunk (0 when none is open).
  std::uint64_t open_chunk_bytes() const;
  bool is_open() const;

 private:
  struct Impl;
  explicit Writer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace pogo::mcap
