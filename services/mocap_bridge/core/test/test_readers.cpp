#include <gtest/gtest.h>

#include "pogo/mocap_bridge/readers.hpp"

namespace pogo::mocap_bridge {
namespace {

const std::vector<std::string> kReaders{"estimator", "radio-bridge", "recorder"};

TEST(Readers, UnderTheLauncherOnlyThoseItStartsCount) {
  EXPECT_EQ(readers_in_graph(kReaders, "emulator mocap-bridge estimator controller radio-bridge recorder"), 3u);
  EXPECT_EQ(readers_in_graph(kReaders, "emulator mocap-bridge estimator controller radio-bridge"), 2u) << "--skip recorder";
  EXPECT_EQ(readers_in_graph(kReaders, "mocap-bridge"), 0u);
  EXPECT_EQ(readers_in_graph(kReaders, "estimators recorder2"), 0u) << "whole names only";
}

TEST(Readers, StartedByHandEveryListedReaderCounts) {
  EXPECT_EQ(readers_in_graph(kReaders, nullptr), 3u);
  EXPECT_EQ(readers_in_graph({}, nullptr), 0u);
}

}  // namespace
}  // namespace pogo::mocap_bridge
