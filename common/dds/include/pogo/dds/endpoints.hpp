#pragma once
// Typed writers and readers over a Participant, with their QoS from a named XML profile
// (stream, latched, event: see deploy/dds/profiles.xml), never from code.

#include <fastdds/dds/core/condition/StatusCondition.hpp>
#include <fastdds/dds/core/status/DeadlineMissedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "pogo/dds/participant.hpp"

namespace pogo::dds {

template <class PubSubType>
class Writer {
 public:
  using Sample = typename PubSubType::type;

  Writer(Participant& p, const std::string& topic_name, const std::string& profile)
      : participant_(p), type_(new PubSubType()) {
    auto* topic = p.topic(topic_name, type_);
    writer_ = p.publisher()->create_datawriter_with_profile(topic, profile);
    if (writer_ == nullptr) throw std::runtime_error("cannot create a writer on " + topic_name + " with profile " + profile);
  }
  ~Writer() { participant_.publisher()->delete_datawriter(writer_); }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  /// False when the middleware refused the sample (counted).
  bool write(const Sample& s) {
    const bool ok = writer_->write(const_cast<Sample*>(&s));
    if (!ok) ++failures_;
    return ok;
  }
  std::uint64_t failures() const { return failures_; }
  /// Readers currently matched (for start-up checks and tests).
  std::size_t matched() const {
    eprosima::fastdds::dds::PublicationMatchedStatus st;
    writer_->get_publication_matched_status(st);
    return static_cast<std::size_t>(st.current_count);
  }

 private:
  Participant& participant_;
  eprosima::fastdds::dds::TypeSupport type_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::uint64_t failures_ = 0;
};

template <class PubSubType>
class Reader {
 public:
  using Sample = typename PubSubType::type;

  Reader(Participant& p, const std::string& topic_name, const std::string& profile)
      : participant_(p), type_(new PubSubType()) {
    auto* topic = p.topic(topic_name, type_);
    reader_ = p.subscriber()->create_datareader_with_profile(topic, profile);
    if (reader_ == nullptr) throw std::runtime_error("cannot create a reader on " + topic_name + " with profile " + profile);
    reader_->get_statuscondition().set_enabled_statuses(eprosima::fastdds::dds::StatusMask::data_available());
  }
  ~Reader() { participant_.subscriber()->delete_datareader(reader_); }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  /// Takes every sample waiting, in arrival order (valid data only).
  std::vector<Sample> take_all() {
    std::vector<Sample> out;
    Sample s;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader_->take_next_sample(&s, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) out.push_back(s);
    }
    return out;
  }

  /// The newest waiting sample, if any; older waiting ones are dropped (latest-value inputs).
  std::optional<Sample> take_latest() {
    auto all = take_all();
    if (all.empty()) return std::nullopt;
    return std::move(all.back());
  }

  /// What wakes a WaitSet when data arrives.
  eprosima::fastdds::dds::StatusCondition& data_condition() { return reader_->get_statuscondition(); }

  /// Deadline misses of this reader since it was created (the deadline is the profile's).
  std::uint64_t deadline_misses() const {
    eprosima::fastdds::dds::RequestedDeadlineMissedStatus st;
    reader_->get_requested_deadline_missed_status(st);
    return static_cast<std::uint64_t>(st.total_count);
  }

  std::size_t matched() const {
    eprosima::fastdds::dds::SubscriptionMatchedStatus st;
    reader_->get_subscription_matched_status(st);
    return static_cast<std::size_t>(st.current_count);
  }

 private:
  Participant& participant_;
  eprosima::fastdds::dds::TypeSupport type_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace pogo::dds
