#pragma once
// A topic of the graph: its name, IDL type and QoS profile. The typed descriptor carries the fastddsgen
// PubSubType as well, so that an endpoint built from it cannot have another type (Writer w(p, kPoseTopic)).
// The table itself is generated from idl/topics.txt into pogo/dds/topics.hpp.

#include <string>
#include <string_view>

namespace pogo::dds {

struct TopicInfo {
  std::string_view name;
  std::string_view type;     ///< fully scoped IDL type name
  std::string_view profile;  ///< data_writer / data_reader profile in deploy/dds/profiles.xml
};

/// A TopicInfo that knows its fastddsgen type (Topic<msg::MocapPosePubSubType>).
template <class PubSubType>
struct Topic : TopicInfo {
  using pubsub_type = PubSubType;
};

/// The reader profile with deep history of a topic's profile class (record_<profile> in deploy/dds/profiles.xml): every
/// sample kept until taken, as the recorder and whoever must not miss one (rates, energy) read.
inline std::string deep_history_profile(std::string_view profile) { return "record_" + std::string(profile); }

}  // namespace pogo::dds
