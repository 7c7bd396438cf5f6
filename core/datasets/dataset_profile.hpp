#pragma once
// DatasetProfile: what a dataset says about itself, so that leaderboards, studies and commands
// never decide by its name — its leaderboard detection sources (each with its sensor kind, its
// score units and the parameter set whose thresholds are in those units), its evaluations
// (similarity, zero distance, height rule, AB3DMOT's metrics) under its protocol, and its class
// mapping. Built in for kitti, vod and synthetic; a KITTI-layout folder declares its sources in
// `dataset.json` (read_folder_profile_file).

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/data/category.hpp"
#include "core/data/kitti_tracking_file.hpp"
#include "core/data/score_units.hpp"
#include "core/eval/similarity.hpp"
#include "core/sim/sensor_model.hpp"

namespace motbench {

// The parameter set (trackers/params/<set>) whose thresholds are in `units`: "vod-smurf" for
// probabilities (tuned on SMURF's scores in [0.1, 1]), "kitti-pointrcnn" for logits (tuned on
// PointRCNN's, from about -1 to 16), "" for unknown units.
std::string parameter_set_for(ScoreUnits units);

// What kind of sensor a source's detections come from: the rows of the seed paper's Table 4.
enum class SensorKind { Other, Label, Lidar, Radar };
// "other", "label", "lidar", "radar".
std::string_view sensor_kind_name(SensorKind kind);
// "label", "lidar" or "radar"; nothing for another name.
std::optional<SensorKind> parse_sensor_kind(std::string_view name);

struct SourceProfile {
  std::string name;
  SensorKind sensor = SensorKind::Other;
  ScoreUnits units = ScoreUnits::Unknown;
  std::string params;  // parameter_set_for(units) unless declared otherwise; "" when none
  // Detections simulated by a model fitted to this real source (dataset.json's "simulates":
  // {"dataset", "detections"}): studies tuned on them are shown on that source's boards.
  std::optional<sim::FittedOn> simulates = std::nullopt;
};

// One evaluation of a dataset's leaderboard, under its protocol.
struct EvaluationProfile {
  SimilarityKind similarity = SimilarityKind::ImageIou;
  std::optional<double> zero_distance;  // metres (centre distance); none: the protocol's
  std::optional<double> min_height;     // px, negative: no height rule; none: the protocol's
  // Metrics evaluated besides the default ones ("samota": AB3DMOT's layout on this board).
  std::vector<std::string> extra_metrics;

  // The board's label: the similarity's name ("3d-iou").
  std::string label() const;
};

struct DatasetProfile {
  std::string protocol;  // "kitti", "vod" (core/eval/protocol.hpp)
  FileConvention convention = FileConvention::KittiCamera;
  // How the type names of its label and results files map to categories: its convention's
  // type_mapping, which every reader applies (parse_type of the convention).
  std::span<const TypeMapping> class_mapping;
  std::vector<SourceProfile> sources;  // the leaderboard's, in board order
  std::vector<EvaluationProfile> evaluations;
  // What the profile could not tell (a folder without dataset.json, a source of unknown units),
  // one sentence each, for the commands to show.
  std::vector<std::string> notes;

  // The profile of a source by name: as listed; labels as detections (any options) have score
  // 1, a probability; any other name has unknown units.
  SourceProfile source(const std::string& name) const;
};

// The built-in profiles.
DatasetProfile kitti_profile();
DatasetProfile vod_profile();
DatasetProfile synthetic_profile();

// `dataset.json` of a KITTI-layout folder: {"sources": {NAME: {"score_units": "probabilities" |
// "logits", "sensor": "label" | "lidar" | "radar", "params": SET}}} ("sensor" and "params"
// optional; "params" defaults to parameter_set_for(units)). InputError naming the file and JSON
// path for anything else.
std::vector<SourceProfile> read_folder_profile_file(const std::string& path);
// The same file's text for `sources` (what `motbench simulate` writes).
std::string folder_profile_json(std::span<const SourceProfile> sources);

// The source a sensor model simulates: its units (sim::score_units_of), their parameter set,
// and its kind — by the source's name for the presets (radar, lidar; perfect is labels), else
// radar for a model with a Doppler summary, else Other.
SourceProfile simulated_source(const std::string& name, const sim::SensorModel& model);

// A folder's profile: its protocol and convention, one evaluation (the protocol's similarity),
// and every source it has (`available`, in that order) with the units `declared` gives it
// (from dataset.json; nullopt when the folder has none). A source the folder does not declare
// keeps unknown units, with a note, except labels and — only when the folder has no
// dataset.json, as before profiles existed — the detectors known by name (pointrcnn, smurf,
// and the synthetic sensors lidar and radar). `folder` names it in notes and errors.
DatasetProfile folder_profile(const std::string& folder, const std::string& protocol,
                              FileConvention convention, const std::vector<std::string>& available,
                              const std::optional<std::vector<SourceProfile>>& declared);

}  // namespace motbench
