// pogo topic hz's rates per vehicle: listed for a few, summarized for a fleet with the starved ones named.
#include <gtest/gtest.h>

#include "pogo/topic/key_rates.hpp"

namespace pogo::topic {
namespace {

TEST(KeyRates, AFewVehiclesAreEachListed) {
  EXPECT_EQ(format_vehicle_rates({{1, 60}, {2, 59}}, 1.0), " (2 vehicles: 1 at 60.0 Hz 2 at 59.0 Hz)");
  EXPECT_EQ(format_vehicle_rates({{1, 60}}, 1.0), "");
}

TEST(KeyRates, AFleetIsSummarizedWithItsSlowVehiclesNamed) {
  std::map<std::uint16_t, std::size_t> counts;
  for (std::uint16_t v = 1; v <= 50; ++v) counts[v] = 60;
  counts[7] = 20;
  counts[31] = 50;
  counts[12] = 61;
  EXPECT_EQ(format_vehicle_rates(counts, 1.0),
            " (50 vehicles: slowest 7 at 20.0 Hz, median 60.0 Hz, fastest 12 at 61.0 Hz; 2 below 90 % of the median: 7 at 20.0 Hz "
            "31 at 50.0 Hz)");
  counts[31] = 60;
  counts[7] = 60;
  EXPECT_EQ(format_vehicle_rates(counts, 2.0), " (50 vehicles: slowest 1 at 30.0 Hz, median 30.0 Hz, fastest 12 at 30.5 Hz)");
}

}  // namespace
}  // namespace pogo::topic
