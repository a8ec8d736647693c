// The emulated accelerometer filters as the firmware's sensors task does: unit gain at rest, -3 dB at 30 Hz, and the
// spring's impact read some 8 ms late.
#include "pogo/emulator/accelerometer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace pogo::emulator {
namespace {

constexpr double kG = 9.81;

TEST(Accelerometer, StartsSettledAndKeepsAConstantReading) {
  Accelerometer acc(kG);
  EXPECT_NEAR(acc.reading_g().z(), 1.0, 1e-12);
  for (int i = 0; i < 100; ++i) acc.sample({0.0, 0.0, kG});
  EXPECT_NEAR(acc.reading_g().z(), 1.0, 1e-9);
  EXPECT_NEAR(acc.reading_g().x(), 0.0, 1e-12);
}

TEST(Accelerometer, HalvesThePowerOfA30HzSine) {
  Accelerometer acc(kG, Eigen::Vector3d::Zero());
  double peak = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const double x = std::sin(2.0 * M_PI * 30.0 * i / 1000.0);
    const double y = acc.sample({x * kG, 0.0, 0.0}).x();
    if (i > 1000) peak = std::max(peak, std::abs(y));
  }
  EXPECT_NEAR(peak, std::sqrt(0.5), 0.01);
}

TEST(Accelerometer, ReadsTheSpringsImpactLate) {
  // A foot arriving at 1 m/s on 395 N/m under 33 g: a half sine of about 10 g over 28 ms (peak at 14 ms), on 1 g.
  Accelerometer acc(kG);
  double peak = 0.0;
  int peak_ms = 0, above_2g_ms = 0;
  for (int i = 0; i < 200; ++i) {
    const double f = i < 28 ? 1.0 + 10.0 * std::sin(M_PI * i / 28.0) : 1.0;
    const double y = acc.sample({0.0, 0.0, f * kG}).z();
    if (y > peak) {
      peak = y;
      peak_ms = i;
    }
    if (y >= 2.0) ++above_2g_ms;
  }
  // Its 18 Hz passes the 30 Hz filter nearly whole, 8 ms late, and rings on a little after the contact.
  EXPECT_NEAR(peak, 10.0, 0.5);
  EXPECT_GE(peak_ms, 20);
  EXPECT_LE(peak_ms, 24);
  EXPECT_GE(above_2g_ms, 28);  // a 10 ms log block sees it at least twice
}

TEST(Accelerometer, ClipsAtTheRangeTheFirmwareSets) {
  Accelerometer acc(kG);
  for (int i = 0; i < 500; ++i) acc.sample({0.0, 0.0, 100.0 * kG});
  EXPECT_NEAR(acc.reading_g().z(), Accelerometer::kRangeG, 1e-6);
}

}  // namespace
}  // namespace pogo::emulator
