// motbench: the command line. Thin: parses arguments, calls the libraries, owns the terminal.
#include <fmt/core.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <map>
#include <memory>
#include <sstream>
#include <string>

#include "cli/build_commit.hpp"
#include "cli/commands.hpp"
#include "cli/huge_page_heap.hpp"
#include "core/io/input_error.hpp"
#include "core/version.hpp"
#include "optim/distributed/cluster.hpp"
#include "trackers/external/external_tracker.hpp"

namespace {

// Each command with the one line `motbench --help` lists for it, as git and cargo do; the
// command's own description (its paragraph) stays in `motbench COMMAND --help`.
struct Command {
  void (*add)(CLI::App&);
  const char* summary;
};

constexpr Command kCommands[] = {
    {motbench::cli::add_data_command, "Describe a dataset: splits, sequences, objects, detections"},
    {motbench::cli::add_simulate_command,
     "Write synthetic scenes (or real labels) with simulated detections in KITTI layout"},
    {motbench::cli::add_sensor_fit_command,
     "Estimate a sensor model from real detections against ground truth"},
    {motbench::cli::add_track_command,
     "Track a dataset's detections with a tracker configuration, write KITTI results"},
    {motbench::cli::add_eval_command,
     "Evaluate KITTI tracking results: HOTA, CLEAR, Identity and sAMOTA per class"},
    {motbench::cli::add_leaderboard_command,
     "Track and evaluate every preset on every dataset: per-class HOTA leaderboards"},
    {motbench::cli::add_show_command,
     "Draw a sequence from above with a tracker's verdicts: one HTML page"},
    {motbench::cli::add_tune_command,
     "Tune a tracker per class and score it on held-out sequences"},
    {motbench::cli::add_bench_command,
     "Run the latency benchmarks and the steps of ci/latency-check's gate"},
};

// Lists a subcommand by its summary when it has one, else by its description.
class SummaryFormatter : public CLI::Formatter {
 public:
  static constexpr std::size_t kSummaryColumn = 16;  // the longest name, "leaderboard", and space
  std::map<std::string, std::string> summaries;

  std::string make_subcommand(const CLI::App* sub) const override {
    const auto it = summaries.find(sub->get_name());
    if (it == summaries.end()) return CLI::Formatter::make_subcommand(sub);
    std::stringstream out;
    CLI::detail::format_help(out, sub->get_display_name(true), it->second, kSummaryColumn);
    return out.str();
  }
};

std::string version_text() {
  return fmt::format("motbench {} (commit {})", motbench::kVersion, motbench::cli::build_commit());
}

void add_commands(CLI::App& app) {
  auto formatter = std::make_shared<SummaryFormatter>();
  formatter->label("SUBCOMMAND", "COMMAND");
  app.formatter(formatter);
  for (const Command& c : kCommands) {
    c.add(app);
    CLI::App* command = app.get_subcommands({}).back();
    command->group("Commands");
    formatter->summaries[command->get_name()] = c.summary;
  }
  // Set after the commands are added: a subcommand inherits its parent's footer.
  app.footer("'motbench COMMAND --help' describes a command and its options.");
}

// Reports an error and gives main its exit code. In a job of several ranks the error may be this
// rank's alone while the others wait for it in a collective call: the job ends here.
int fail(const motbench::ClusterSession& session, int code, const std::string& message) {
  const std::string line = "motbench: " + message;
  if (motbench::Cluster::world().size() > 1) session.abort_job(code, line);
  fmt::print(stderr, "{}\n", line);
  return code;
}

// The command run: the deepest subcommand parsed ("data info", "tune").
const CLI::App& command_run(const CLI::App& app) {
  const CLI::App* command = &app;
  for (auto subs = command->get_subcommands(); !subs.empty(); subs = command->get_subcommands())
    command = subs.front();
  return *command;
}

// An input error of no file and no place is about a value of the command line when its field
// is one of the command's flags (field "split": --split): say so, as for a file.
std::string naming_the_flag(const CLI::App& app, const motbench::InputError& e) {
  if (!e.file().empty() || !e.where().empty() || e.field().empty()) return e.what();
  std::string flag = "--" + e.field();
  std::replace(flag.begin(), flag.end(), '_', '-');
  for (const CLI::Option* o : command_run(app).get_options())
    if (o->check_name(flag)) return motbench::InputError(flag, "", e.field(), e.message()).what();
  return e.what();
}

}  // namespace

int main(int argc, char** argv) {
  const motbench::ClusterSession session(argc, argv);
  motbench::cli::use_huge_pages_for_heap();
  CLI::App app{
      "motbench: 3D multi-object tracking by detection on imaging radar and lidar.\n"
      "Tunes trackers, produces per-class HOTA leaderboards, tracks latency.",
      "motbench"};
  app.set_version_flag("--version", version_text());
  app.require_subcommand(1);
  add_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Before any work: every rank of a job meets it alike, and only rank 0 prints.
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const motbench::AgreedFailure& e) {
    // Every rank has the same error at the same point: rank 0 reports it, all exit alike.
    if (motbench::Cluster::world().is_root()) fmt::print(stderr, "motbench: {}\n", e.what());
    return e.exit_code;
  } catch (const motbench::InputError& e) {
    return fail(session, 2, naming_the_flag(app, e));
  } catch (const motbench::cli::UsageError& e) {
    return fail(session, 2, e.what());
  } catch (const motbench::ExternalTrackerFailure& e) {
    // The user's tracker failed, not motbench: no "internal error".
    return fail(session, 1, e.what());
  } catch (const std::exception& e) {
    return fail(session, 1, std::string("internal error: ") + e.what());
  }
  return 0;
}
