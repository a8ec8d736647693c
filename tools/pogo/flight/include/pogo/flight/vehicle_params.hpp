#pragma once
// The options every flying tool shares: where the vehicle is seen from (--source) and the vehicle parameter file
// whose rotor power model turns the telemetry's motor forces into joules (--vehicle-params).

#include <CLI/CLI.hpp>
#include <string>

#include "pogo/flight/flight_session.hpp"

namespace pogo::flight {

void add_source_options(CLI::App& app, std::string& source, std::string& vehicle_params);

/// The rotor power model of a vehicle parameter file (empty: the shipped deploy/params/crazyflie21_pogo.yaml).
model::RotorPowerParams load_power(const std::string& vehicle_params);

/// Session options from those two: `source` auto|truth|vehicle, `vehicle_params` a file or empty for the shipped
/// deploy/params/crazyflie21_pogo.yaml. Throws config::ParamError naming the file and key.
SessionOptions session_options(const std::string& vehicle_params, const std::string& source);

}  // namespace pogo::flight
