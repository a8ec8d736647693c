#include "pogo/clock/clock_table.hpp"

#include <gtest/gtest.h>

namespace pogo::clock {
namespace {

graph::ClockOffset offset(const std::string& service, const std::string& peer, double ms, bool same_host) {
  graph::ClockOffset o;
  o.service = service;
  o.peer = peer;
  o.offset_ns = static_cast<std::int64_t>(ms * 1e6);
  o.round_trip_ns = same_host ? 0 : 2'000'000;
  o.same_host = same_host;
  return o;
}

using Latest = std::map<std::pair<std::string, std::string>, graph::ClockOffset>;

void put(Latest& l, const graph::ClockOffset& o) { l[{o.service, o.peer}] = o; }

TEST(ClockTable, OffsetsOfOneHostAreNeverCalledWithinABoundTheyExceed) {
  // The fault campaign's graph: every service on one host, two of them 300 ms apart after a step of its clock.
  Latest l;
  put(l, offset("pogo-controller", "pogo-estimator", -300.0, true));
  put(l, offset("pogo-estimator", "pogo-controller", 300.0, true));
  put(l, offset("pogo-estimator", "pogo-mocap-bridge", 0.0, true));
  const ClockTable t = clock_table(l, 0.02);
  EXPECT_EQ(t.exit_code, 0);  // exact, and compared through: no synchronisation fault
  EXPECT_EQ(t.summary.find("within"), std::string::npos) << t.summary;
  EXPECT_NE(t.summary.find("no offsets between hosts"), std::string::npos) << t.summary;
  EXPECT_NE(t.summary.find("3 between processes of one host, exact, 2 of them beyond 20 ms (up to 300.0 ms"), std::string::npos)
      << t.summary;
  EXPECT_NE(t.rows.find("apart on one host"), std::string::npos) << t.rows;
}

TEST(ClockTable, OffsetsBetweenHostsAreJudgedByTheBound) {
  Latest l;
  put(l, offset("pogo-radio-bridge", "pogo-controller", 8.0, false));
  put(l, offset("pogo-estimator", "pogo-mocap-bridge", 0.0, true));
  ClockTable t = clock_table(l, 0.02);
  EXPECT_EQ(t.exit_code, 0);
  EXPECT_EQ(t.summary, "all 1 offsets between hosts within 20 ms; 1 between processes of one host, exact, none beyond 20 ms");
  put(l, offset("pogo-estimator", "pogo-controller", 300.0, false));
  t = clock_table(l, 0.02);
  EXPECT_EQ(t.exit_code, 1);
  EXPECT_EQ(t.summary.rfind("1 of 2 offsets between hosts beyond 20 ms: synchronise", 0), 0u) << t.summary;
  EXPECT_NE(t.rows.find("BEYOND THE BOUND"), std::string::npos);
}

}  // namespace
}  // namespace pogo::clock
