#pragma once
// Test names for suites parameterised by bitstream: "v4_1" and so on.

#include <gtest/gtest.h>

#include <string>

#include "pogo/natnet/version.hpp"

namespace pogo::natnet::test {

inline std::string bitstream_param_name(const ::testing::TestParamInfo<Bitstream>& p) {
  std::string n = bitstream_name(p.param);
  n[1] = '_';
  return "v" + n;
}

}  // namespace pogo::natnet::test
