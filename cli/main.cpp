// motbench: the command line. Thin: parses arguments, calls the libraries, owns the terminal.
#include <fmt/core.h>

#include <cstdio>
#include <exception>

#include "cli/commands.hpp"
#include "cli/huge_page_heap.hpp"
#include "core/io/input_error.hpp"
#include "core/version.hpp"

int main(int argc, char** argv) {
  motbench::cli::use_huge_pages_for_heap();
  CLI::App app{
      "motbench: 3D multi-object tracking by detection on imaging radar and lidar.\n"
      "Tunes trackers, produces per-class HOTA leaderboards, tracks latency.",
      "motbench"};
  app.set_version_flag("--version", motbench::kVersion);
  app.require_subcommand(1);
  motbench::cli::add_data_command(app);
  motbench::cli::add_simulate_command(app);
  motbench::cli::add_sensor_fit_command(app);
  motbench::cli::add_track_command(app);
  motbench::cli::add_eval_command(app);
  motbench::cli::add_leaderboard_command(app);
  motbench::cli::add_tune_command(app);
  motbench::cli::add_bench_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const motbench::InputError& e) {
    fmt::print(stderr, "motbench: {}\n", e.what());
    return 2;
  } catch (const motbench::cli::UsageError& e) {
    fmt::print(stderr, "motbench: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "motbench: internal error: {}\n", e.what());
    return 1;
  }
  return 0;
}
