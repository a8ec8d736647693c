#pragma once
// The paper's Fig. 10 from the flights' power traces: electrical motor power (the rotor power model's watts) over the
// window, hover and bounce, one panel per height (the first flight of each), through gnuplot.

#include <filesystem>
#include <vector>

#include "pogo/experiment/flight_result.hpp"

namespace pogo::experiment {

/// Writes DIR/motor_power.csv (t_s, then hover and bounce watts per height) and DIR/motor_power.png.
void plot_motor_power(const std::filesystem::path& dir, const std::vector<FlightResult>& first_of_each_height,
                      const std::string& caption);

}  // namespace pogo::experiment
