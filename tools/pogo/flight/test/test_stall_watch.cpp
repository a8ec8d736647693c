// The flying tools' stall watch: samples taken after a long absence are no stall; a source or a heartbeat that stopped is.
#include <gtest/gtest.h>

#include "pogo/flight/stall_watch.hpp"

namespace pogo::flight {
namespace {

TEST(StallWatch, SamplesWaitingAfterALongAbsenceAreNoStall) {
  StallWatch w(1.0, 1.5);
  w.took(10.0, true, {"pogo-estimator"});
  // Away 3 s (a take-off answered only on its fifth request): the readers held the samples that came meanwhile.
  w.took(13.0, true, {"pogo-estimator"});
  EXPECT_FALSE(w.silent(13.0, "the emulator's truth"));
}

TEST(StallWatch, ASourceThatStoppedIsAStallCountedFromItsLastSamples) {
  StallWatch w(1.0, 1.5);
  w.took(10.0, true, {});
  w.took(10.5, false, {});
  EXPECT_FALSE(w.silent(10.9, "the emulator's truth"));
  w.took(11.2, false, {});
  EXPECT_EQ(w.silent(11.2, "the emulator's truth"), "no sample from the emulator's truth for 1.2 s: the graph died or stalled");
}

TEST(StallWatch, AServiceWhoseHeartbeatStoppedIsNamed) {
  StallWatch w(1.0, 1.5);
  w.took(10.0, true, {"pogo-estimator", "pogo-controller"});
  w.took(12.0, true, {"pogo-controller"});
  EXPECT_FALSE(w.silent(12.0, "x"));
  w.took(12.6, true, {"pogo-controller"});
  EXPECT_EQ(w.silent(12.6, "x"), "pogo-estimator has sent no status for 2.6 s: it died or stalled (see the graph's log)");
}

TEST(StallWatch, NothingYetIsNoStall) {
  const StallWatch w(1.0, 1.5);
  EXPECT_FALSE(w.silent(100.0, "x"));
}

}  // namespace
}  // namespace pogo::flight
