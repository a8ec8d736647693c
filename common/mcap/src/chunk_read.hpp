#pragma once
// The pieces both reading paths share: walking records in a byte range, and opening a Chunk
// (limits, decompression, CRC) and walking the Schema, Channel and Message records inside it.

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "pogo/mcap/reader.hpp"
#include "record_codec.hpp"

namespace pogo::mcap::detail {

struct RecordView {
  std::uint8_t opcode = 0;
  std::uint64_t offset = 0;  ///< of the opcode byte
  std::span<const std::uint8_t> body;
  std::uint64_t end() const { return offset + kRecordPrefixBytes + body.size(); }
};

/// The record starting at `offset`, or a kTruncated error when its prefix or body passes the end of
/// `bytes` (`what_region` names the region in the message, e.g. "data section").
pogo::proto::Result<RecordView> record_at_offset(std::span<const std::uint8_t> bytes, std::uint64_t offset,
                                                 const std::string& file, const char* what_region);

/// Decompresses and CRC-checks the Chunk whose record is `chunk`; the result is the uncompressed records,
/// a view into `chunk.body` for an uncompressed chunk or into `scratch` otherwise.
pogo::proto::Result<std::span<const std::uint8_t>> open_chunk(const RecordView& chunk, const std::string& file,
                                                              std::vector<std::uint8_t>& scratch,
                                                              ChunkHeader* header_out = nullptr);

/// Calls `visit(record)` for each record of an opened chunk (RecordView::offset relative to the
/// uncompressed records); stops with kBadRecord when a record does not fit. `visit` returns an
/// error to stop.
pogo::proto::Status for_each_chunk_record(std::span<const std::uint8_t> records, std::uint64_t chunk_offset,
                                          const std::string& file,
                                          const std::function<pogo::proto::Status(const RecordView&)>& visit);

}  // namespace pogo::mcap::detail
