#pragma once
// The MCAP records this library reads and writes, as plain values (MCAP specification, foxglove/mcap
// website/docs/spec). Times are nanoseconds since the recording's epoch (the graph clock,
// CLOCK_REALTIME ns). Field names follow the specification so a reader of both sees the same words.

#include <array>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace pogo::mcap {

/// The 8 bytes that open and close every MCAP file (major version '0').
inline constexpr std::array<std::uint8_t, 8> kMagic = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};

enum class Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

struct Header {
  std::string profile;  ///< "" for DDS (omgidl + cdr) recordings; "ros2" etc. for other profiles
  std::string library;  ///< free-form name of the writer
};

struct Schema {
  std::uint16_t id = 0;  ///< never 0 in a valid file
  std::string name;      ///< for DDS: the fully scoped IDL type name, e.g. "pogo::msg::VehicleState"
  std::string encoding;  ///< e.g. "omgidl"
  std::vector<std::uint8_t> data;
  std::string_view data_text() const {
    return {reinterpret_cast<const char*>(data.data()), data.size()};
  }
};

struct Channel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;  ///< 0: no schema
  std::string topic;
  std::string message_encoding;  ///< e.g. "cdr"
  std::map<std::string, std::string> metadata;
};

/// One message as the reader delivers it. `data` points into the reader's decompressed chunk and is
/// valid only during the visit call that receives it: copy it to keep it.
struct Message {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
  std::span<const std::uint8_t> data;
};

struct Metadata {
  std::string name;
  std::map<std::string, std::string> metadata;
};

struct Statistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0;
  std::uint32_t attachment_count = 0;
  std::uint32_t metadata_count = 0;
  std::uint32_t chunk_count = 0;
  std::uint64_t message_start_time = 0;  ///< ns, earliest message log_time (0 when there are no messages)
  std::uint64_t message_end_time = 0;    ///< ns, latest message log_time (0 when there are no messages)
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

struct ChunkIndex {
  std::uint64_t message_start_time = 0;  ///< ns
  std::uint64_t message_end_time = 0;    ///< ns
  std::uint64_t chunk_start_offset = 0;  ///< of the Chunk record (its opcode byte) from the start of the file
  std::uint64_t chunk_length = 0;        ///< whole Chunk record: opcode, length and body
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;  ///< channel id -> MessageIndex record offset
  std::uint64_t message_index_length = 0;  ///< all MessageIndex records after the chunk, in bytes
  std::string compression;                 ///< "zstd", "lz4" or "" (none)
  std::uint64_t compressed_size = 0;       ///< of the chunk's records field
  std::uint64_t uncompressed_size = 0;
};

struct MetadataIndex {
  std::uint64_t offset = 0;  ///< of the Metadata record from the start of the file
  std::uint64_t length = 0;  ///< whole record: opcode, length and body
  std::string name;
};

struct SummaryOffset {
  Opcode group_opcode = Opcode::kSchema;
  std::uint64_t group_start = 0;
  std::uint64_t group_length = 0;
};

}  // namespace pogo::mcap
