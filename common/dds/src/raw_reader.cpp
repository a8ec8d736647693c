#include "pogo/dds/raw_reader.hpp"

#include <cstring>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <stdexcept>

namespace pogo::dds {

using eprosima::fastrtps::rtps::SerializedPayload_t;

RawType::RawType(const std::string& type_name, bool keyed, std::uint32_t max_bytes) {
  setName(type_name.c_str());
  m_typeSize = max_bytes;
  m_isGetKeyDefined = keyed;
}

bool RawType::serialize(void* data, SerializedPayload_t* payload) {
  const auto* s = static_cast<RawSample*>(data);
  if (s->cdr.size() < 4 || s->cdr.size() > payload->max_size) return false;
  std::memcpy(payload->data, s->cdr.data(), s->cdr.size());
  payload->length = static_cast<uint32_t>(s->cdr.size());
  payload->encapsulation = (s->cdr[1] & 1) != 0 ? CDR_LE : CDR_BE;
  return true;
}

bool RawType::deserialize(SerializedPayload_t* payload, void* data) {
  auto* s = static_cast<RawSample*>(data);
  s->cdr.assign(payload->data, payload->data + payload->length);
  return true;
}

std::function<uint32_t()> RawType::getSerializedSizeProvider(void* data) {
  const auto size = static_cast<uint32_t>(static_cast<RawSample*>(data)->cdr.size());
  return [size] { return size; };
}

void* RawType::createData() { return new RawSample(); }

void RawType::deleteData(void* data) { delete static_cast<RawSample*>(data); }

bool RawType::getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool) {
  // Without the type we cannot compute the key; writers of keyed topics send the key hash with each
  // sample, and that is what instances are told apart by.
  *handle = eprosima::fastrtps::rtps::InstanceHandle_t();
  return m_isGetKeyDefined;
}

RawReader::RawReader(Participant& p, const std::string& topic_name, const std::string& type_name, bool keyed,
                     const std::string& profile)
    : participant_(p), type_name_(type_name), type_(new RawType(type_name, keyed)) {
  auto* topic = p.topic(topic_name, type_);
  reader_ = p.subscriber()->create_datareader_with_profile(topic, profile);
  if (reader_ == nullptr) throw std::runtime_error("cannot create a raw reader on " + topic_name);
  reader_->get_statuscondition().set_enabled_statuses(eprosima::fastdds::dds::StatusMask::data_available());
}

RawReader::~RawReader() { participant_.subscriber()->delete_datareader(reader_); }

std::vector<RawSample> RawReader::take_all() {
  std::vector<RawSample> out;
  RawSample s;
  eprosima::fastdds::dds::SampleInfo info;
  while (reader_->take_next_sample(&s, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    s.source_stamp_ns = info.source_timestamp.to_ns();
    s.reception_stamp_ns = info.reception_timestamp.to_ns();
    out.push_back(s);
  }
  return out;
}

}  // namespace pogo::dds
