#include "pogo/recorder/recording.hpp"

#include <algorithm>
#include <stdexcept>

#include "pogo/graph/stamps.hpp"

namespace pogo::recorder {

namespace {

std::uint64_t unsigned_ns(std::int64_t t) { return t < 0 ? 0 : static_cast<std::uint64_t>(t); }

std::uint64_t to_ns(double seconds) { return static_cast<std::uint64_t>(graph::to_ns(seconds)); }

}  // namespace

Recording::Recording(const RecordingParams& params, std::filesystem::path base, SchemaLookup schemas,
                     std::vector<mcap::Metadata> metadata, std::string library)
    : params_(params),
      base_(std::move(base)),
      schemas_(std::move(schemas)),
      metadata_(std::move(metadata)),
      library_(std::move(library)),
      filter_(params.include, params.exclude) {
  params_.validate();
  if (!schemas_) throw std::invalid_argument("Recording: no schema lookup");
  if (base_.empty()) throw std::invalid_argument("Recording: empty file base name");
  if (const auto s = open_next(); !s) throw std::runtime_error(s.error().message);
}

proto::Status Recording::open_next() {
  if (writer_) {
    if (auto s = writer_->close(); !s) return s;
    writer_.reset();
  }
  std::filesystem::path path = base_;
  if (params_.splits()) {
    path += "_" + std::to_string(files_.size());
  }
  path += ".mcap";
  mcap::WriterOptions options;
  options.compression = params_.compression;
  options.chunk_size_bytes = params_.chunk_size_bytes;
  options.chunk_duration_ns = to_ns(params_.chunk_duration_s);
  options.library = library_;
  auto w = mcap::Writer::open(path.string(), options);
  if (!w) return w.error();
  writer_.emplace(std::move(w).value());
  files_.push_back(path);
  file_first_ns_.reset();
  schema_ids_.clear();
  channel_ids_.clear();
  for (const auto& m : metadata_) {
    if (auto s = writer_->add_metadata(m.name, m.metadata); !s) return s;
  }
  return proto::ok_status();
}

proto::Result<std::uint16_t> Recording::channel_for(std::string_view topic, std::string_view type_name) {
  if (const auto it = channel_ids_.find(topic); it != channel_ids_.end()) return it->second;
  std::uint16_t schema_id = 0;
  if (const auto it = schema_ids_.find(type_name); it != schema_ids_.end()) {
    schema_id = it->second;
  } else if (const auto idl = schemas_(type_name)) {
    auto id = writer_->add_schema(std::string(type_name), "omgidl", *idl);
    if (!id) return id.error();
    schema_id = *id;
    schema_ids_.emplace(std::string(type_name), schema_id);
  }
  // The type name travels in the channel metadata too, so a schemaless channel still says what it holds.
  auto id = writer_->add_channel(schema_id, std::string(topic), "cdr", {{"dds_type", std::string(type_name)}});
  if (!id) return id.error();
  channel_ids_.emplace(std::string(topic), *id);
  return *id;
}

proto::Status Recording::split_if_due(std::uint64_t now_ns) {
  if (!params_.splits() || !file_first_ns_) return proto::ok_status();
  const bool by_time = params_.split_duration_s > 0.0 && now_ns >= *file_first_ns_ &&
                       now_ns - *file_first_ns_ >= to_ns(params_.split_duration_s);
  const bool by_size = params_.split_size_bytes > 0 &&
                       writer_->bytes_written() + writer_->open_chunk_bytes() >= params_.split_size_bytes;
  return by_time || by_size ? open_next() : proto::ok_status();
}

proto::Status Recording::record(std::string_view topic, std::string_view type_name, std::span<const std::uint8_t> cdr,
                                std::int64_t publish_ns, std::int64_t receive_ns) {
  if (closed_) return proto::make_error(proto::Errc::kClosed, "recording already closed");
  const std::uint64_t log_ns = unsigned_ns(receive_ns);
  if (auto s = split_if_due(log_ns); !s) return s;
  auto channel = channel_for(topic, type_name);
  if (!channel) return channel.error();
  auto& count = topics_[std::string(topic)];
  if (count.type_name.empty()) count.type_name = std::string(type_name);
  std::uint32_t& seq = sequences_[std::string(topic)];
  if (auto s = writer_->write(*channel, seq, log_ns, unsigned_ns(publish_ns), cdr); !s) return s;
  ++seq;
  ++count.messages;
  count.bytes += cdr.size();
  ++messages_;
  if (schema_ids_.find(type_name) == schema_ids_.end()) ++schemaless_;
  file_first_ns_ = file_first_ns_ ? std::min(*file_first_ns_, log_ns) : log_ns;
  return proto::ok_status();
}

proto::Status Recording::tick(std::int64_t now_ns) {
  if (closed_) return proto::ok_status();
  if (auto s = split_if_due(unsigned_ns(now_ns)); !s) return s;
  return writer_->close_chunk_if_older(unsigned_ns(now_ns));
}

proto::Status Recording::close() {
  if (closed_) return proto::ok_status();
  closed_ = true;
  return writer_->close();
}

}  // namespace pogo::recorder
