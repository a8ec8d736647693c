#include "pogo/flight/vehicle_params.hpp"

#include "pogo/config/param_file.hpp"
#include "pogo/sim/study_params.hpp"

namespace pogo::flight {

void add_source_options(CLI::App& app, std::string& source, std::string& vehicle_params) {
  app.add_option("--source", source,
                 "where the vehicle is seen from: truth (the emulator's), vehicle (its estimated state and its own motor PWM, "
                 "as in the lab), auto (truth when the emulator's comes)")
      ->check(CLI::IsMember({"auto", "truth", "vehicle"}))
      ->capture_default_str();
  app.add_option("--vehicle-params", vehicle_params,
                 "vehicle parameters whose power: section gives the joules of the motor PWM (default: "
                 "deploy/params/crazyflie21_pogo.yaml)")
      ->check(CLI::ExistingFile);
}

model::RotorPowerParams load_power(const std::string& vehicle_params) {
  const auto path = vehicle_params.empty() ? sim::params_dir() / "crazyflie21_pogo.yaml" : std::filesystem::path(vehicle_params);
  return sim::load_quad_study(config::ParamFile::load(path)).vehicle.power;
}

SessionOptions session_options(const std::string& vehicle_params, const std::string& source) {
  SessionOptions o;
  o.power = load_power(vehicle_params);
  if (source == "truth") o.source = Source::kTruth;
  if (source == "vehicle") o.source = Source::kVehicle;
  return o;
}

}  // namespace pogo::flight
