// The parameter struct, its loader and the shipped deploy/estimator.yaml.
#include <gtest/gtest.h>

#include <string>

#include "pogo/estimator/estimator.hpp"
#include "estimator_test_support.hpp"

namespace pogo::estimator {
namespace {

const char* const kGood = R"(estimator:
  position_sigma_m: 0.0005
  attitude_sigma_rad: 0.005
  jerk_density_m2ps5: 100.0
  angular_accel_density_rad2ps3: 10.0
  impact_velocity_sigma_mps: 3.0
  impact_rate_sigma_radps: 6.0
  impact_max_height_m: 0.15
  initial_velocity_sigma_mps: 2.0
  initial_accel_sigma_mps2: 10.0
  initial_rate_sigma_radps: 10.0
  gate_nis: 16.27
  reinit_after_rejections: 3
  predict_for_s: 0.1
  pose_timeout_s: 0.05
  quaternion_norm_tolerance: 0.001
)";

EstimatorParams load(const std::string& yaml) {
  const auto file = config::ParamFile::from_string(yaml, "est.yaml");
  return load_estimator_params(file.root().section("estimator"));
}

/// The ParamError message of loading `yaml`, or "" if it loads.
std::string error_of(const std::string& yaml) {
  try {
    load(yaml);
  } catch (const config::ParamError& e) {
    return e.what();
  }
  return "";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

TEST(EstimatorParams, ShippedFileHoldsTheDefaults) {
  EXPECT_EQ(test::shipped(), EstimatorParams{});
  EXPECT_EQ(load(kGood), EstimatorParams{});
  EXPECT_NO_THROW(EstimatorParams{}.validate());
}

TEST(EstimatorParams, MissingKeyIsNamed) {
  EXPECT_EQ(error_of(replaced(kGood, "  gate_nis: 16.27\n", "")), "est.yaml: key 'estimator.gate_nis': missing");
}

TEST(EstimatorParams, UnknownKeyIsNamed) {
  EXPECT_EQ(error_of(std::string(kGood) + "  gate_nsi: 3\n"), "est.yaml: key 'estimator.gate_nsi': unknown key");
}

TEST(EstimatorParams, NegativeKeyIsNamed) {
  EXPECT_EQ(error_of(replaced(kGood, "position_sigma_m: 0.0005", "position_sigma_m: -5")),
            "est.yaml: key 'estimator.position_sigma_m': must be positive, got -5");
  EXPECT_EQ(error_of(replaced(kGood, "jerk_density_m2ps5: 100.0", "jerk_density_m2ps5: -1")),
            "est.yaml: key 'estimator.jerk_density_m2ps5': must not be negative, got -1");
}

TEST(EstimatorParams, OutOfRangeAndMalformedKeysAreNamed) {
  EXPECT_EQ(error_of(replaced(kGood, "reinit_after_rejections: 3", "reinit_after_rejections: 2.5")),
            "est.yaml: key 'estimator.reinit_after_rejections': must be a whole number, got 2.5");
  // The vehicle bound is the DDS profile's, not the file's: an old file that still sets it is told so.
  EXPECT_EQ(error_of(std::string(kGood) + "  max_vehicles: 16\n"), "est.yaml: key 'estimator.max_vehicles': unknown key");
  EXPECT_EQ(error_of(replaced(kGood, "predict_for_s: 0.1", "predict_for_s: 60")),
            "est.yaml: key 'estimator.predict_for_s': must be at most 10, got 60");
  EXPECT_EQ(error_of(replaced(kGood, "gate_nis: 16.27", "gate_nis: .nan")),
            "est.yaml: key 'estimator.gate_nis': must be finite, got .nan");
  EXPECT_EQ(error_of(replaced(kGood, "gate_nis: 16.27", "gate_nis: high")),
            "est.yaml: key 'estimator.gate_nis': must be a number, got 'high'");
}

TEST(EstimatorParams, ConstructorsValidate) {
  EstimatorParams p;
  p.attitude_sigma_rad = 0.0;
  try {
    Estimator est(p);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "estimator parameter 'attitude_sigma_rad': must be positive, got 0");
  }
  p = EstimatorParams{};
  p.quaternion_norm_tolerance = std::nan("");
  EXPECT_THROW(VehicleFilter(1, p), std::invalid_argument);
}

}  // namespace
}  // namespace pogo::estimator
