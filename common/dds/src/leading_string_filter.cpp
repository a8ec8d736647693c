#include "pogo/dds/leading_string_filter.hpp"

#include <string>

#include "pogo/dds/raw_key.hpp"

namespace pogo::dds {
namespace {

using eprosima::fastdds::dds::IContentFilter;
using eprosima::fastdds::dds::IContentFilterFactory;
using eprosima::fastrtps::types::ReturnCode_t;

class LeadingStringFilter final : public IContentFilter {
 public:
  std::string value;
  bool evaluate(const SerializedPayload& payload, const FilterSampleInfo&, const GUID_t&) const override {
    return leading_string_equals({payload.data, payload.length}, value);
  }
};

class Factory final : public IContentFilterFactory {
 public:
  ReturnCode_t create_content_filter(const char*, const char*, const eprosima::fastdds::dds::TopicDataType*, const char*,
                                     const ParameterSeq& parameters, IContentFilter*& instance) override {
    if (parameters.length() != 1 || parameters[0] == nullptr) return ReturnCode_t::RETCODE_BAD_PARAMETER;
    // A new instance, or the one Fast DDS hands back to change its parameters (always one of this class's).
    auto* filter = instance != nullptr ? static_cast<LeadingStringFilter*>(instance) : new LeadingStringFilter();
    filter->value = parameters[0];
    instance = filter;
    return ReturnCode_t::RETCODE_OK;
  }
  ReturnCode_t delete_content_filter(const char*, IContentFilter* instance) override {
    delete static_cast<LeadingStringFilter*>(instance);
    return ReturnCode_t::RETCODE_OK;
  }
};

}  // namespace

IContentFilterFactory& leading_string_filter_factory() {
  static Factory factory;
  return factory;
}

bool leading_string_equals(std::span<const std::uint8_t> cdr, std::string_view value) {
  const auto text = leading_string(cdr);
  return text && text->chars == value;
}

}  // namespace pogo::dds
