#pragma once
// A content filter class on the first member of a sample, a string: a reader sees only the samples whose first member
// equals the filter's one parameter, and the writers (every participant of the project registers the class) apply it
// before sending, so the other samples never reach the reader's host. For pogo/clock/echo: each service takes only the
// echoes of its own probes (ClockProbe's first member is the requester). Fast DDS's own SQL filter cannot serve: it
// needs the types' TypeObjects, which the generated code does not carry.
#include <cstdint>
#include <span>
#include <string_view>

#include <fastdds/dds/topic/IContentFilterFactory.hpp>

namespace pogo::dds {

inline constexpr const char* kLeadingStringFilter = "POGO_LEADING_STRING";

/// The factory of kLeadingStringFilter filters (one parameter: the value, unquoted).
eprosima::fastdds::dds::IContentFilterFactory& leading_string_filter_factory();

/// Whether the CDR sample (encapsulation header first; plain CDR, either byte order) begins with a string equal to
/// `value`. Total: false for anything malformed.
bool leading_string_equals(std::span<const std::uint8_t> cdr, std::string_view value);

}  // namespace pogo::dds
