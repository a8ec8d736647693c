#include "pogo/dds/leading_string_filter.hpp"

#include <string>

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
  if (cdr.size() < 8 || cdr[0] != 0x00 || cdr[1] > 0x01) return false;  // CDR_BE (0x0000) or CDR_LE (0x0001) only
  const bool little = cdr[1] == 0x01;
  const std::uint32_t length = little ? cdr[4] | (cdr[5] << 8) | (cdr[6] << 16) | (static_cast<std::uint32_t>(cdr[7]) << 24)
                                      : (static_cast<std::uint32_t>(cdr[4]) << 24) | (cdr[5] << 16) | (cdr[6] << 8) | cdr[7];
  // The length counts the terminating NUL.
  if (length == 0 || length - 1 != value.size() || cdr.size() - 8 < length || cdr[8 + value.size()] != 0) return false;
  return std::string_view(reinterpret_cast<const char*>(cdr.data() + 8), value.size()) == value;
}

}  // namespace pogo::dds
