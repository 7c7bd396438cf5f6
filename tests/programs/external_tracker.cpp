// A tracker program for the tests of external trackers (trackers/external): it reads the
// detections motbench writes and tracks them with a built-in preset, so its results can be
// compared with the preset's own; a "behaviour" in its configuration makes it fail in each way
// motbench must report.
//
//   external_tracker --config F --detections D [--output O] --frames N --convention C
// Configuration: {"preset": "ab3dmot", "params": "vod-smurf", "layer": {...},
//   "frame_interval": 0.1, "behaviour": "track" | "exit" | "hang" | "garbage" | "silent",
//   "fail_above": {"path": JSON pointer into the layer, "value": number}}
// Without --output the rows go to standard output.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "core/data/tracking_results_file.hpp"
#include "core/io/json_document.hpp"
#include "core/io/text_file.hpp"
#include "trackers/tracker_factory.hpp"

namespace {

using nlohmann::json;
using namespace motbench;

std::map<std::string, std::string> arguments(int argc, char** argv) {
  std::map<std::string, std::string> out;
  for (int i = 1; i + 1 < argc; i += 2) out[argv[i]] = argv[i + 1];
  return out;
}

FileConvention convention_named(const std::string& name) {
  return name == "vod-radar" ? FileConvention::VodRadar : FileConvention::KittiCamera;
}

// True when the configuration asks to fail at this point of a study's space.
bool fails_here(const json& config) {
  if (!config.contains("fail_above")) return false;
  const json& rule = config["fail_above"];
  const json::json_pointer path(rule.at("path").get<std::string>());
  return config.at("layer").at(path).get<double>() > rule.at("value").get<double>();
}

std::string tracked_rows(const json& config, const std::map<std::string, std::string>& args) {
  const std::size_t frames = std::stoul(args.at("--frames"));
  const FileConvention convention = convention_named(args.at("--convention"));
  Sequence sequence;
  sequence.name = "external";
  for (std::size_t f = 0; f < frames; ++f)
    sequence.timestamps.push_back(static_cast<double>(f) * config.value("frame_interval", 0.1));
  sequence.ground_truth.resize(frames);
  sequence.detections["input"] =
      read_tracking_results_as_detections(args.at("--detections"), frames, convention);
  std::vector<ConfigLayer> layers =
      tracker_config_layers(config.at("preset").get<std::string>(), config.value("params", ""));
  if (config.contains("layer")) layers.push_back(ConfigLayer{"fixture layer", config["layer"]});
  MultiClassTracker tracker = build_tracker(TrackerConfig(std::move(layers)));
  return format_tracking_results(tracker.run(sequence, "input"), convention,
                                 NumberFormat::Shortest);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const auto args = arguments(argc, argv);
    const std::string config_file = args.at("--config");
    const json config = parse_json_document(config_file, read_text_file(config_file));
    const std::string behaviour = config.value("behaviour", "track");
    if (behaviour == "exit" || fails_here(config)) {
      std::cerr << "fixture: failing on purpose\nsecond line of stderr\n";
      return 3;
    }
    if (behaviour == "hang") std::this_thread::sleep_for(std::chrono::seconds(30));
    if (behaviour == "silent") return 0;
    const std::string rows = behaviour == "garbage" ? std::string("this is not a results file\n")
                                                    : tracked_rows(config, args);
    if (args.count("--output"))
      write_file_atomically(args.at("--output"), rows);
    else
      std::cout << rows;
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "fixture: " << e.what() << "\n";
    return 4;
  }
}
