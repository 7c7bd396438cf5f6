#include "results/leaderboard_study.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>

#include "core/io/input_error.hpp"
#include "core/io/json_document.hpp"
#include "core/io/text_file.hpp"
#include "trackers/sequence_tracking.hpp"

namespace motbench {

namespace {

namespace fs = std::filesystem;

// The folder's own name, also for "studies/x/" and ".".
std::string base_name(const std::string& folder) {
  fs::path p = fs::absolute(fs::path(folder)).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

std::string required_file(const std::string& folder, const char* name) {
  const std::string path = (fs::path(folder) / name).string();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw InputError(path, "", "",
                     "missing: a study folder (written by motbench tune) holds tracker.json and "
                     "study.json");
  return path;
}

std::string string_field(const std::string& file, const nlohmann::json& object, const char* key) {
  const auto it = object.find(key);
  if (it == object.end() || !it->is_string() || it->get<std::string>().empty())
    throw InputError(file, "/tuned_on", key, "missing, or not a non-empty string");
  return it->get<std::string>();
}

TunedOn tuned_on_of(const std::string& file, const nlohmann::json& study) {
  if (!study.is_object()) throw InputError(file, "", "", "must be a JSON object");
  const auto it = study.find("tuned_on");
  if (it == study.end())
    throw InputError(file, "", "tuned_on",
                     "missing: the leaderboard needs the data a study was tuned on");
  if (!it->is_object())
    throw InputError(file, "/tuned_on", "tuned_on",
                     "expected {\"dataset\", \"detections\", \"sequences\"}");
  TunedOn on{string_field(file, *it, "dataset"), string_field(file, *it, "detections"), {}};
  const auto seqs = it->find("sequences");
  if (seqs == it->end() || !seqs->is_array())
    throw InputError(file, "/tuned_on", "sequences", "missing, or not an array of names");
  if (seqs->empty())
    throw InputError(file, "/tuned_on/sequences", "sequences", "lists no sequence");
  for (std::size_t i = 0; i < seqs->size(); ++i) {
    if (!(*seqs)[i].is_string())
      throw InputError(file, "/tuned_on/sequences/" + std::to_string(i), "sequences",
                       "not a sequence name (a string)");
    on.sequences.push_back((*seqs)[i].get<std::string>());
  }
  if (const auto sim = it->find("simulation_of"); sim != it->end()) {
    if (!sim->is_object())
      throw InputError(file, "/tuned_on/simulation_of", "simulation_of",
                       "expected {\"dataset\", \"detections\"}");
    on.simulation_of =
        sim::FittedOn{string_field(file, *sim, "dataset"), string_field(file, *sim, "detections")};
  }
  // A pipeline search's classes that chose a given configuration (candidate "given:<name>").
  if (const auto classes = study.find("classes"); classes != study.end() && classes->is_object())
    for (const auto& [cls, c] : classes->items()) {
      if (!c.is_object()) continue;
      const auto it = c.find("candidate");
      if (it != c.end() && it->is_string() && it->get<std::string>().starts_with("given:"))
        on.given.emplace_back(cls, it->get<std::string>());
    }
  return on;
}

}  // namespace

TunedStudy read_tuned_study(const std::string& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    throw InputError(folder, "", "", "not a folder (a study written by motbench tune)");
  const std::string tracker_file = required_file(folder, "tracker.json");
  const std::string study_file = required_file(folder, "study.json");
  const nlohmann::json study = parse_json_document(study_file, read_text_file(study_file));
  TunedOn on = tuned_on_of(study_file, study);
  bool offline = false;
  if (const auto it = study.find("offline"); it != study.end()) {
    if (!it->is_boolean()) throw InputError(study_file, "", "offline", "not true or false");
    offline = it->get<bool>();
  }
  TrackerConfig config = load_tracker_config(tracker_file, "");
  // The configuration has the last word: a study that says "online" but filters its tracks
  // with later frames is still offline (and building the tracker checks the file now).
  offline = offline || is_offline(config);
  return TunedStudy{folder, "tuned:" + base_name(folder), std::move(config), std::move(on),
                    offline};
}

bool shown_on(const TunedStudy& study, const std::string& dataset, const std::string& source) {
  const std::optional<sim::FittedOn>& real = study.tuned_on.simulation_of;
  return (study.tuned_on.dataset == dataset && study.tuned_on.detections == source) ||
         (real && real->dataset == dataset && real->detections == source);
}

void check_not_tuned_on(const TunedStudy& study, const std::vector<std::string>& sequences,
                        const std::string& board) {
  std::vector<std::string> shared;
  for (const std::string& s : sequences)
    if (std::find(study.tuned_on.sequences.begin(), study.tuned_on.sequences.end(), s) !=
        study.tuned_on.sequences.end())
      shared.push_back(s);
  if (!shared.empty())
    throw InputError(study.folder, "", "",
                     fmt::format("tuned on sequence{} {}, which the board {} shows: a study is "
                                 "never scored on the sequences it was tuned on",
                                 shared.size() == 1 ? "" : "s", fmt::join(shared, ", "), board));
}

}  // namespace motbench
