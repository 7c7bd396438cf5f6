#pragma once
// One function per `motbench` subcommand; each registers its options and its callback on the
// app. The callbacks throw motbench::InputError for bad input (exit 2).

#include <CLI/CLI.hpp>

namespace motbench::cli {

void add_data_command(CLI::App& app);
void add_simulate_command(CLI::App& app);
void add_sensor_fit_command(CLI::App& app);
void add_track_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_leaderboard_command(CLI::App& app);
void add_tune_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_show_command(CLI::App& app);

// Thrown by a command for a usage problem that CLI11 cannot see (exit 2).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace motbench::cli
