#include "pogo/dds/leading_string_filter.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace pogo::dds {
namespace {

std::vector<std::uint8_t> cdr(bool little, const std::string& s, std::uint32_t declared) {
  std::vector<std::uint8_t> out{0x00, static_cast<std::uint8_t>(little ? 0x01 : 0x00), 0x00, 0x00};
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(declared >> (little ? 8 * i : 8 * (3 - i))));
  out.insert(out.end(), s.begin(), s.end());
  out.push_back(0);
  out.insert(out.end(), {0xAA, 0xBB, 0xCC});  // the rest of the sample
  return out;
}

TEST(LeadingStringFilter, MatchesTheFirstStringInEitherByteOrder) {
  for (bool little : {true, false}) {
    EXPECT_TRUE(leading_string_equals(cdr(little, "pogo-estimator", 15), "pogo-estimator"));
    EXPECT_FALSE(leading_string_equals(cdr(little, "pogo-estimator", 15), "pogo-estimato"));
    EXPECT_FALSE(leading_string_equals(cdr(little, "pogo-estimator", 15), "pogo-estimator-2"));
  }
  EXPECT_TRUE(leading_string_equals(cdr(true, "", 1), ""));
}

TEST(LeadingStringFilter, MalformedSamplesPassNothing) {
  auto c = cdr(true, "pogo-controller", 16);
  EXPECT_FALSE(leading_string_equals(std::span(c).first(10), "pogo-controller")) << "cut short";
  EXPECT_FALSE(leading_string_equals(cdr(true, "pogo-controller", 0xFFFFFFFF), "pogo-controller")) << "a length past the end";
  EXPECT_FALSE(leading_string_equals(cdr(true, "pogo-controller", 0), "pogo-controller"));
  c[8 + 15] = 'x';  // no terminating NUL where the length says
  EXPECT_FALSE(leading_string_equals(c, "pogo-controller"));
  auto pl = cdr(true, "pogo-controller", 16);
  pl[1] = 0x03;  // PL_CDR_LE: not the plain CDR our types are written in
  EXPECT_FALSE(leading_string_equals(pl, "pogo-controller"));
  EXPECT_FALSE(leading_string_equals({}, ""));
}

}  // namespace
}  // namespace pogo::dds
