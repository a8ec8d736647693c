#include "pogo/dds/profile_qos.hpp"

#include <stdexcept>

namespace pogo::dds {
namespace {

using eprosima::fastrtps::types::ReturnCode_t;

// The period in nanoseconds (0 for the infinite default), the policy left infinite.
std::int64_t take_out(eprosima::fastdds::dds::DeadlineQosPolicy& deadline) {
  const eprosima::fastdds::dds::DeadlineQosPolicy none;
  const std::int64_t ns = deadline.period == none.period ? 0 : deadline.period.to_ns();
  deadline = none;
  return ns;
}

}  // namespace

eprosima::fastdds::dds::DataReaderQos reader_qos(const Participant& p, const std::string& profile, std::int64_t& deadline_ns) {
  eprosima::fastdds::dds::DataReaderQos qos;
  if (p.subscriber()->get_datareader_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("no data_reader profile '" + profile + "' in the DDS profiles");
  }
  deadline_ns = take_out(qos.deadline());
  return qos;
}

eprosima::fastdds::dds::DataWriterQos writer_qos(const Participant& p, const std::string& profile) {
  eprosima::fastdds::dds::DataWriterQos qos;
  if (p.publisher()->get_datawriter_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("no data_writer profile '" + profile + "' in the DDS profiles");
  }
  take_out(qos.deadline());
  return qos;
}

}  // namespace pogo::dds
