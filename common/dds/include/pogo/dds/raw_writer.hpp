#pragma once
// A type-agnostic publication: it writes already-serialized CDR samples (4-byte encapsulation header
// included, as recorded) on a topic of a type given by name, so playback needs no compile-time
// knowledge of the types. With the key's layout it computes the same key hash as the typed writers,
// so typed readers keep one instance per vehicle (or service) exactly as in the recorded graph.

#include <cstdint>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <span>
#include <string>

#include "pogo/dds/participant.hpp"
#include "pogo/dds/raw_key.hpp"
#include "pogo/dds/raw_reader.hpp"

namespace pogo::dds {

class RawWriter {
 public:
  /// `key` must match the IDL type (KeyLayout::none() for unkeyed types, never opaque()): keyed and
  /// unkeyed endpoints do not match. Throws std::invalid_argument for an opaque key layout and
  /// std::runtime_error when the middleware refuses the writer (an unknown profile).
  RawWriter(Participant& p, const std::string& topic_name, const std::string& type_name, const KeyLayout& key,
            const std::string& profile, std::uint32_t max_bytes = 64 * 1024);
  ~RawWriter();
  RawWriter(const RawWriter&) = delete;
  RawWriter& operator=(const RawWriter&) = delete;

  /// False (and counted) when the sample is malformed (no encapsulation header, cut inside its key,
  /// larger than max_bytes) or the middleware refused it. The source timestamp is the middleware's now.
  bool write(std::span<const std::uint8_t> cdr);
  /// The same with the given source timestamp (graph clock ns, not negative), e.g. the recorded publish time.
  bool write(std::span<const std::uint8_t> cdr, std::int64_t source_stamp_ns);

  std::uint64_t failures() const { return failures_; }
  /// Readers currently matched.
  std::size_t matched() const;
  const std::string& topic_name() const { return topic_name_; }

 private:
  bool write_sample(std::span<const std::uint8_t> cdr, const eprosima::fastrtps::Time_t* stamp);

  Participant& participant_;
  std::string topic_name_;
  KeyLayout key_;
  std::uint32_t max_bytes_;
  eprosima::fastdds::dds::TypeSupport type_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  RawSample sample_;  ///< reused, so a write allocates only when a sample outgrows the last
  std::uint64_t failures_ = 0;
};

}  // namespace pogo::dds
