#include <gtest/gtest.h>

#include <cmath>

#include "pogo/controller/touchdown.hpp"

namespace pogo::controller {
namespace {

constexpr std::int64_t kS = 1'000'000'000;
constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kT0 = 1'700'000'000LL * kS;
constexpr double kG = 9.81;
constexpr double kM = 0.033;
const SinkModel kSink{kM, kG, 0.29, 0.018};

double seconds_after(std::optional<graph::StampNs> t, graph::StampNs from) {
  EXPECT_TRUE(t.has_value());
  return t ? 1e-9 * static_cast<double>(*t - from) : -1.0;
}

TEST(Touchdown, FromAHoverTheLevelSinkTakesItsClosedFormTime) {
  const LastFlight hover{kT0, 0.3, 0.0, 1.0, kM * kG, {}};  // the weight held: no motion until the level thrust
  const double sink = kG - 0.29 / kM;
  EXPECT_NEAR(seconds_after(predicted_touchdown_ns(hover, kT0 + kS / 20, kSink), kT0), 0.05 + std::sqrt(2 * 0.282 / sink), 1e-6);
}

TEST(Touchdown, AFallUnderTheHeldThrustCanTouchBeforeTheLevelStarts) {
  const LastFlight falling{kT0, 0.1, -2.0, 1.0, 0.0, {}};  // motors idle: free fall from 0.1 m at 2 m/s
  // 0.082 m = 2 t + g t^2 / 2
  const double t = (-2.0 + std::sqrt(4.0 + 2 * kG * 0.082)) / kG;
  EXPECT_NEAR(seconds_after(predicted_touchdown_ns(falling, kT0 + kS, kSink), kT0), t, 1e-6);
}

TEST(Touchdown, ARiseIsFollowedToItsTopAndBack) {
  const LastFlight rising{kT0, 0.3, 1.0, 1.0, kM * kG, {}};
  const double sink = kG - 0.29 / kM;
  // Level from kT0: up for 1/sink s, 0.5/sink m higher, then down from there.
  const double expected = 1.0 / sink + std::sqrt(2 * (0.282 + 0.5 / sink) / sink);
  EXPECT_NEAR(seconds_after(predicted_touchdown_ns(rising, kT0, kSink), kT0), expected, 1e-6);
}

TEST(Touchdown, TheHeldThrustActsAlongTheTiltedAxis) {
  const LastFlight tilted{kT0, 0.3, 0.0, 0.5, kM * kG, {}};  // 60 degrees: half the weight held
  const double fall_s = 0.1;
  const double z = 0.3 - 0.5 * (kG / 2) * fall_s * fall_s;
  const double v = -(kG / 2) * fall_s;
  const double sink = kG - 0.29 / kM;
  const double rest = (v + std::sqrt(v * v + 2 * sink * (z - 0.018))) / sink;
  EXPECT_NEAR(seconds_after(predicted_touchdown_ns(tilted, kT0 + kS / 10, kSink), kT0), fall_s + rest, 1e-6);
}

TEST(Touchdown, AVehicleAlreadyTouchingIsDownAtItsLastState) {
  const LastFlight down{kT0, 0.01, -1.0, 1.0, 0.0, {}};
  EXPECT_EQ(predicted_touchdown_ns(down, kT0 + kS, kSink), kT0);
}

TEST(Touchdown, ALevelThrustThatHoldsTheWeightNeverComesDown) {
  const LastFlight hover{kT0, 0.3, 0.0, 1.0, kM * kG, {}};
  EXPECT_FALSE(predicted_touchdown_ns(hover, kT0, SinkModel{kM, kG, kM * kG * 1.1, 0.018}).has_value());
}

TEST(Touchdown, EachThrustCommandedSinceTheLastMeasuredStateActsOverItsStretch) {
  // The weight held for 0.1 s, then motors idle for 0.1 s (on predicted states), then the level thrust.
  LastFlight last{kT0, 0.3, 0.0, 1.0, kM * kG, {}};
  last.commanded(kT0 + 100 * kMs, 0.0, 1.0);
  const graph::StampNs level_from = kT0 + 200 * kMs;
  const auto t = predicted_touchdown_ns(last, level_from, SinkModel{kM, kG, 0.29, 0.018});
  ASSERT_TRUE(t);
  // After 0.1 s of free fall: 0.3 - g/2 (0.1)^2 high, falling at g 0.1; then the level sink's closed form.
  const double z = 0.3 - 0.5 * kG * 0.01, v = -kG * 0.1, a = 0.29 / kM - kG, gap = z - 0.018;
  const double rest_s = (-v - std::sqrt(v * v - 2.0 * a * gap)) / a;
  EXPECT_NEAR(1e-9 * static_cast<double>(*t - level_from), rest_s, 1e-6);
  // The same with one newest thrust for the whole first stretch would be another time.
  LastFlight newest{kT0, 0.3, 0.0, 1.0, 0.0, {}};
  EXPECT_NE(predicted_touchdown_ns(newest, level_from, SinkModel{kM, kG, 0.29, 0.018}), t);
}

}  // namespace
}  // namespace pogo::controller
