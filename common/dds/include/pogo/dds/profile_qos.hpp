#pragma once
// Endpoint QoS from the named XML profiles (deploy/dds/profiles.xml), with the one change the layer
// makes: a profile's deadline is taken out of the entity and counted by a DeadlineMonitor (see
// deadline_monitor.hpp for why), so the profile stays the one place the deadline is set.

#include <cstdint>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <string>

#include "pogo/dds/participant.hpp"

namespace pogo::dds {

/// The data_reader profile's QoS without its deadline, whose period (0: none) goes to deadline_ns.
/// Throws std::runtime_error naming the profile when the profiles file has no such data_reader.
eprosima::fastdds::dds::DataReaderQos reader_qos(const Participant& p, const std::string& profile, std::int64_t& deadline_ns);

/// The data_writer profile's QoS without its deadline (a writer offering none matches every reader of
/// ours, which request none). Throws std::runtime_error naming the profile when there is no such one.
eprosima::fastdds::dds::DataWriterQos writer_qos(const Participant& p, const std::string& profile);

}  // namespace pogo::dds
