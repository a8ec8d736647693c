#pragma once
// The subcommands of the `pogo` umbrella tool. Each registers its options on the CLI11 app and
// returns the process exit code when run.

#include <CLI/CLI.hpp>
#include <functional>

namespace pogo::cli {

using Runner = std::function<int()>;

Runner add_sim_command(CLI::App& app);
Runner add_sweep_command(CLI::App& app);
Runner add_launch_command(CLI::App& app);
Runner add_goal_command(CLI::App& app);
Runner add_topic_command(CLI::App& app);
Runner add_mission_command(CLI::App& app);
Runner add_experiment_command(CLI::App& app);
Runner add_param_command(CLI::App& app);
Runner add_log_command(CLI::App& app);
Runner add_emulator_command(CLI::App& app);
Runner add_info_command(CLI::App& app);
Runner add_play_command(CLI::App& app);
Runner add_report_command(CLI::App& app);
Runner add_replay_command(CLI::App& app);
Runner add_clock_command(CLI::App& app);
Runner add_security_command(CLI::App& app);
Runner add_fleet_command(CLI::App& app);

}  // namespace pogo::cli
