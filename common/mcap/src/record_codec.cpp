#include "record_codec.hpp"

#include "byte_io.hpp"

namespace pogo::mcap::detail {
namespace {

/// Writes the opcode and a length placeholder; the returned position is filled by end_record.
std::size_t begin_record(Buffer& out, Opcode op) {
  out.push_back(static_cast<std::uint8_t>(op));
  const std::size_t at = out.size();
  out.resize(out.size() + 8);
  return at;
}

void end_record(Buffer& out, std::size_t at) {
  const std::uint64_t n = out.size() - at - 8;
  for (std::size_t i = 0; i < 8; ++i) out[at + i] = static_cast<std::uint8_t>(n >> (8 * i));
}

template <class T>
std::optional<T> if_ok(const ByteReader& r, T value) {
  if (!r.ok()) return std::nullopt;
  return value;
}

}  // namespace

void append_header(Buffer& out, const Header& h) {
  const auto at = begin_record(out, Opcode::kHeader);
  ByteWriter w(out);
  w.string(h.profile);
  w.string(h.library);
  end_record(out, at);
}

void append_schema(Buffer& out, const Schema& s) {
  const auto at = begin_record(out, Opcode::kSchema);
  ByteWriter w(out);
  w.u16(s.id);
  w.string(s.name);
  w.string(s.encoding);
  w.u32(static_cast<std::uint32_t>(s.data.size()));
  w.bytes(s.data);
  end_record(out, at);
}

void append_channel(Buffer& out, const Channel& c) {
  const auto at = begin_record(out, Opcode::kChannel);
  ByteWriter w(out);
  w.u16(c.id);
  w.u16(c.schema_id);
  w.string(c.topic);
  w.string(c.message_encoding);
  w.string_map(c.metadata);
  end_record(out, at);
}

void append_message(Buffer& out, std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time,
                    std::uint64_t publish_time, std::span<const std::uint8_t> data) {
  ByteWriter w(out);
  w.u8(static_cast<std::uint8_t>(Opcode::kMessage));
  w.u64(kMessageFixedBytes + data.size());
  w.u16(channel_id);
  w.u32(sequence);
  w.u64(log_time);
  w.u64(publish_time);
  w.bytes(data);
}

void append_chunk(Buffer& out, std::uint64_t start, std::uint64_t end, std::uint64_t uncompressed_size,
                  std::uint32_t uncompressed_crc, std::string_view compression,
                  std::span<const std::uint8_t> records) {
  const auto at = begin_record(out, Opcode::kChunk);
  ByteWriter w(out);
  w.u64(start);
  w.u64(end);
  w.u64(uncompressed_size);
  w.u32(uncompressed_crc);
  w.string(compression);
  w.u64(records.size());
  w.bytes(records);
  end_record(out, at);
}

void append_message_index(Buffer& out, std::uint16_t channel_id, std::span<const MessageIndexEntry> entries) {
  const auto at = begin_record(out, Opcode::kMessageIndex);
  ByteWriter w(out);
  w.u16(channel_id);
  w.u32(static_cast<std::uint32_t>(entries.size() * 16));
  for (const auto& e : entries) {
    w.u64(e.log_time);
    w.u64(e.offset);
  }
  end_record(out, at);
}

void append_chunk_index(Buffer& out, const ChunkIndex& c) {
  const auto at = begin_record(out, Opcode::kChunkIndex);
  ByteWriter w(out);
  w.u64(c.message_start_time);
  w.u64(c.message_end_time);
  w.u64(c.chunk_start_offset);
  w.u64(c.chunk_length);
  w.u16_u64_map(c.message_index_offsets);
  w.u64(c.message_index_length);
  w.string(c.compression);
  w.u64(c.compressed_size);
  w.u64(c.uncompressed_size);
  end_record(out, at);
}

void append_statistics(Buffer& out, const Statistics& s) {
  const auto at = begin_record(out, Opcode::kStatistics);
  ByteWriter w(out);
  w.u64(s.message_count);
  w.u16(s.schema_count);
  w.u32(s.channel_count);
  w.u32(s.attachment_count);
  w.u32(s.metadata_count);
  w.u32(s.chunk_count);
  w.u64(s.message_start_time);
  w.u64(s.message_end_time);
  w.u16_u64_map(s.channel_message_counts);
  end_record(out, at);
}

void append_metadata(Buffer& out, const Metadata& m) {
  const auto at = begin_record(out, Opcode::kMetadata);
  ByteWriter w(out);
  w.string(m.name);
  w.string_map(m.metadata);
  end_record(out, at);
}

void append_metadata_index(Buffer& out, const MetadataIndex& m) {
  const auto at = begin_record(out, Opcode::kMetadataIndex);
  ByteWriter w(out);
  w.u64(m.offset);
  w.u64(m.length);
  w.string(m.name);
  end_record(out, at);
}

void append_summary_offset(Buffer& out, const SummaryOffset& s) {
  const auto at = begin_record(out, Opcode::kSummaryOffset);
  ByteWriter w(out);
  w.u8(static_cast<std::uint8_t>(s.group_opcode));
  w.u64(s.group_start);
  w.u64(s.group_length);
  end_record(out, at);
}

void append_data_end(Buffer& out, std::uint32_t data_section_crc) {
  const auto at = begin_record(out, Opcode::kDataEnd);
  ByteWriter(out).u32(data_section_crc);
  end_record(out, at);
}

void append_footer_prefix(Buffer& out, std::uint64_t summary_start, std::uint64_t summary_offset_start) {
  ByteWriter w(out);
  w.u8(static_cast<std::uint8_t>(Opcode::kFooter));
  w.u64(kFooterBodyBytes);
  w.u64(summary_start);
  w.u64(summary_offset_start);
}

void finish_footer(Buffer& out, std::uint32_t summary_crc) { ByteWriter(out).u32(summary_crc); }

std::optional<Header> decode_header(std::span<const std::uint8_t> body) {
  ByteReader r(body);
  Header h;
  h.profile = r.string();
  h.library = r.string();
  return if_ok(r, std::move(h));
}

std::optional<Schema> decode_schema(std::span<const std::uint8_t> body) {
  ByteReader r(body);
  Schema s;
  s.id = r.u16();
  s.name = r.string();
  s.encoding = r.string();
  const auto data = r.bytes32();
  s.data.assign(data.begin(), data.end());
  return if_ok(r, std::move(s));
}

std::optional<Channel> decode_channel(std::span<const std::uint8_t> body) {
  ByteReader r(body);
  Channel c;
  c.id = r.u16();
  c.schema_id = r.u16();
  c.topic = r.string();
  c.message_encoding = r.string();
  c.metadata = r.string_map();
  return if_ok(r, std::move(c));
}

std::optional<Message> decode_message(std::span<const std::uint8_t> body) {
  ByteReader r(body);
  Message m;
  m.channel_id = r.u16();
  m.sequence = r.u32();
  m.log_time_ns = r.u64();
  m.publish_time_ns = r.u64();
  if (!r.ok()) return std::nullopt;
  m.data = body.subspan(kMessageFixedBytes);
  return m;
}

std::optional<ChunkHeader> decode_chunk(std::span<const std::uint8_t> body) {
  ByteReader r(body);
  ChunkHeader c;
  c.message_start_time = r.u64();
  c.message_end_time = r.u64();
  c.uncompressed_size = r.u64();
  c.uncompressed_crc = r.u32();
  c.compression = r.string();
  c.records = r.bytes64();
  return if_ok(r, std::move(c));
}

std::optional<MessageIndexHead> decode_message_index_head(std::span<const std::uint8_t> body) {
  ByteReader r(body);
  const std::uint16_t channel = r.u16();
  const std::uint32_t n = r.u32();
  r.bytes(n);
  if (!r.ok() || n % 16 != 0) return std::nullopt;
  return MessageIndexHead{channel, n / 16};
}

std::optional<ChunkIndex> decode_chunk_index(std::span<const std::uint8_t> body) {
  ByteReader r(body);
  ChunkIndex c;
  c.message_start_time = r.u64();
  c.message_end_time = r.u64();
  c.chunk_start_offset = r.u64();
  c.chunk_length = r.u64();
  c.message_index_offsets = r.u16_u64_map();
  c.message_index_length = r.u64();
  c.compression = r.string();
  c.compressed_size = r.u64();
  c.uncompressed_size = r.u64();
  return if_ok(r, std::move(c));
}

std::optional<Statistics> decode_statistics(std::span<const std::uint8_t> body) {
  ByteReader r(body);
  Statistics s;
  s.message_count = r.u64();
  s.schema_count = r.u16();
  s.channel_count = r.u32();
  s.attachment_count = r.u32();
  s.metadata_count = r.u32();
  s.chunk_count = r.u32();
  s.message_start_time = r.u64();
  s.message_end_time = r.u64();
  s.channel_message_counts = r.u16_u64_map();
  return if_ok(r, std::move(s));
}

std::optional<Metadata> decode_metadata(std::span<const std::uint8_t> body) {
  ByteReader r(body);
  Metadata m;
  m.name = r.string();
  m.metadata = r.string_map();
  return if_ok(r, std::move(m));
}

std::optional<MetadataIndex> decode_metadata_index(std::span<const std::uint8_t> body) {
  ByteReader r(body);
  MetadataIndex m;
  m.offset = r.u64();
  m.length = r.u64();
  m.name = r.string();
  return if_ok(r, std::move(m));
}

std::optional<std::uint32_t> decode_data_end(std::span<const std::uint8_t> body) {
  ByteReader r(body);
  const std::uint32_t crc = r.u32();
  return if_ok(r, crc);
}

std::optional<Footer> decode_footer(std::span<const std::uint8_t> body) {
  ByteReader r(body);
  Footer f;
  f.summary_start = r.u64();
  f.summary_offset_start = r.u64();
  f.summary_crc = r.u32();
  return if_ok(r, f);
}

}  // namespace pogo::mcap::detail
