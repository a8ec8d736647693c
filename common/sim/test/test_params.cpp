// Parameter files: the shipped ones load; every kind of bad value is an error naming key and file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "pogo/config/param_file.hpp"
#include "pogo/sim/study_params.hpp"
#include "sim_test_support.hpp"

namespace pogo {
namespace {

using config::ParamError;
using config::ParamFile;

std::string shipped_planar_text() {
  std::ifstream in(sim::params_dir() / "planar_study.yaml");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string error_of(const std::string& yaml) {
  try {
    sim::load_planar_study(ParamFile::from_string(yaml, "bad.yaml"));
  } catch (const ParamError& e) {
    return e.what();
  }
  return "no error";
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(Params, ShippedFilesLoadWithThePapersValues) {
  const sim::PlanarStudy p = test::planar_study();
  EXPECT_DOUBLE_EQ(p.vehicle.mass_kg, 0.05);
  EXPECT_DOUBLE_EQ(p.vehicle.pogo.spring_k_npm, 400.0);
  EXPECT_DOUBLE_EQ(p.scenario.goal_m.z(), 0.8);
  EXPECT_EQ(p.scenario.integrator, model::Integrator::kRk4) << "the converged integrator at the study's step";
  EXPECT_DOUBLE_EQ(p.vehicle.power.propeller_diameter_m, 0.045);
  const sim::QuadStudy q = test::quad_study();
  EXPECT_DOUBLE_EQ(q.vehicle.pogo.spring_k_npm, 394.58);
  EXPECT_DOUBLE_EQ(q.vehicle.inertia_kgm2.z(), 29.261652e-6);
}

TEST(Params, MissingKeyIsNamed) {
  const std::string e = error_of(replace(shipped_planar_text(), "  damping_nspm: 1.0\n", ""));
  EXPECT_NE(e.find("bad.yaml: key 'pogo.damping_nspm': missing"), std::string::npos) << e;
}

TEST(Params, UnknownKeyIsNamed) {
  const std::string e = error_of(replace(shipped_planar_text(), "  damping_nspm: 1.0\n", "  damping_nspm: 1.0\n  dampign: 2\n"));
  EXPECT_NE(e.find("bad.yaml: key 'pogo.dampign': unknown key"), std::string::npos) << e;
}

TEST(Params, NegativeValueIsNamed) {
  const std::string e = error_of(replace(shipped_planar_text(), "spring_k_npm: 400.0", "spring_k_npm: -400.0"));
  EXPECT_NE(e.find("bad.yaml: key 'pogo.spring_k_npm': must be positive, got -400"), std::string::npos) << e;
}

TEST(Params, NonFiniteValueIsNamed) {
  const std::string e = error_of(replace(shipped_planar_text(), "mass_kg: 0.05", "mass_kg: .nan"));
  EXPECT_NE(e.find("bad.yaml: key 'vehicle.mass_kg': must be finite"), std::string::npos) << e;
  const std::string inf = error_of(replace(shipped_planar_text(), "damping_nspm: 1.0", "damping_nspm: .inf"));
  EXPECT_NE(inf.find("key 'pogo.damping_nspm': must be finite"), std::string::npos) << inf;
}

TEST(Params, NotANumberAndBadChoiceAreNamed) {
  const std::string e = error_of(replace(shipped_planar_text(), "k_theta: 20.0", "k_theta: twenty"));
  EXPECT_NE(e.find("key 'controller.k_theta': must be a number, got 'twenty'"), std::string::npos) << e;
  const std::string c = error_of(replace(shipped_planar_text(), "integrator: rk4", "integrator: leapfrog"));
  EXPECT_NE(c.find("key 'scenario.integrator': must be one of euler, rk4, got 'leapfrog'"), std::string::npos) << c;
}

TEST(Params, PowerModelKeysAreChecked) {
  const std::string fm = error_of(replace(shipped_planar_text(), "figure_of_merit: 0.17", "figure_of_merit: 1.5"));
  EXPECT_NE(fm.find("key 'power.figure_of_merit'"), std::string::npos) << fm;
  const std::string gone = error_of(replace(shipped_planar_text(), "  idle_power_w: 0.96", ""));
  EXPECT_NE(gone.find("key 'power.idle_power_w': missing"), std::string::npos) << gone;
}

TEST(Params, A3dStepThatCannotResolveTheContactIsAnErrorAtLoad) {
  std::ifstream in(sim::params_dir() / "crazyflie21_pogo.yaml");
  const std::string text(std::istreambuf_iterator<char>(in), {});
  const std::string stiff = replace(text, "spring_k_npm: 394.58", "spring_k_npm: 1.0e6");
  try {
    sim::load_quad_study(ParamFile::from_string(stiff, "stiff.yaml"));
    FAIL() << "a 1e6 N/m stick loaded at 1 ms";
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("stiff.yaml: scenario.dt_s = 0.001 s does not resolve"), std::string::npos) << e.what();
  }
}

TEST(Params, AThrustScaleOutsideItsRangeIsNamed) {
  std::ifstream in(sim::params_dir() / "crazyflie21_pogo.yaml");
  const std::string text(std::istreambuf_iterator<char>(in), {});
  EXPECT_EQ(test::quad_study().vehicle.thrust_scale, 1.0);
  try {
    sim::load_quad_study(ParamFile::from_string(replace(text, "thrust_scale: 1.0", "thrust_scale: 0.3"), "scaled.yaml"));
    FAIL() << "a thrust scale of 0.3 loaded";
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("scaled.yaml: key 'vehicle.thrust_scale': must be in [0.5, 2], got 0.3"), std::string::npos)
        << e.what();
  }
  try {
    sim::load_quad_study(ParamFile::from_string(replace(text, "  thrust_scale: 1.0", "  #"), "unscaled.yaml"));
    FAIL() << "a 3-D plant file without thrust_scale loaded";
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'vehicle.thrust_scale': missing"), std::string::npos) << e.what();
  }
  // The model's own check, for a plant built without a file.
  model::QuadParams p = test::quad_study().vehicle;
  p.thrust_scale = 0.3;
  try {
    p.validate();
    FAIL() << "QuadParams with a thrust scale of 0.3 validated";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("vehicle.thrust_scale"), std::string::npos) << e.what();
  }
}

TEST(Params, InconsistentLengthsAreNamed) {
  const std::string e = error_of(replace(shipped_planar_text(), "min_length_m: 0.01", "min_length_m: 0.06"));
  EXPECT_NE(e.find("key 'pogo.min_length_m': must be below rest_length_m"), std::string::npos) << e;
}

TEST(Params, MissingFileAndBrokenYamlAreErrors) {
  EXPECT_THROW(ParamFile::load("/nonexistent/params.yaml"), ParamError);
  EXPECT_THROW(ParamFile::from_string("vehicle: [1, 2", "broken.yaml"), ParamError);
  // A folder (--config DIR) is named as such, not a stream error without a file name.
  const std::string dir = std::filesystem::temp_directory_path().string();
  try {
    (void)ParamFile::load(dir);
    FAIL() << "a folder loaded as a parameter file";
  } catch (const ParamError& e) {
    EXPECT_EQ(std::string(e.what()), dir + ": is a folder, not a parameter file");
  }
}

TEST(Params, OverridesChangeExistingKeysOnly) {
  ParamFile f = ParamFile::from_string(shipped_planar_text(), "planar.yaml");
  f.set("pogo.spring_k_npm=250");
  EXPECT_DOUBLE_EQ(sim::load_planar_study(f).vehicle.pogo.spring_k_npm, 250.0);
  try {
    f.set("pogo.spring_kk=3");
    FAIL() << "unknown override accepted";
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'pogo.spring_kk': unknown key"), std::string::npos) << e.what();
  }
  EXPECT_THROW(f.set("no_equals_sign"), ParamError);
  f.set("pogo.spring_k_npm=-1");
  EXPECT_THROW(sim::load_planar_study(f), ParamError);
}

}  // namespace
}  // namespace pogo
