#pragma once
// SensorModel: how a detector turns ground truth into detections, per class — detection
// probability by range, bursty misses (two-state Markov chain), box noise, Poisson false
// positives (single-frame clutter or persistent ghosts), score distributions and an optional
// Doppler radial velocity. One JSON file holds a whole model; presets radar, lidar, perfect.

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/data/category.hpp"
#include "core/data/score_units.hpp"

namespace motbench::sim {

// The value at u in [0, 1] of a quantile table (values at probabilities 0, 1 / (n - 1), ..., 1,
// n >= 2), linear between them.
double quantile_at(const std::vector<double>& quantiles, double u);

// A normal distribution cut to [min, max] (values outside are drawn again); or, when
// `quantiles` is set, the distribution with those quantiles at probabilities 0, 1 / (n - 1),
// ..., 1 (linear between them; sensor-fit's measured scores, whose shape a cut normal misses).
struct ScoreDistribution {
  // The quantiles of the scores of objects up to `max_range` (beyond the previous bin's).
  struct RangeBin {
    double max_range = 0;
    std::vector<double> quantiles;  // at least two, non-decreasing
  };
  double mean = 1, sigma = 0, min = 1, max = 1;
  std::vector<double> quantiles{};  // empty, or at least two, non-decreasing
  // When set (increasing max_range; the last bin also holds everything farther), a detection's
  // score comes from its range's bin instead: a detector scores near objects higher.
  std::vector<RangeBin> by_range{};

  // The quantiles that hold for an object at `range`: its bin's, else `quantiles`.
  const std::vector<double>& quantiles_at(double range) const;
};

struct FalsePositiveModel {
  double rate = 0;           // mean number of false detections of this class per frame
  double mean_lifetime = 1;  // frames a false detection persists (1 = single-frame clutter)
  // Share of false detections placed near a real object (any class), at a distance drawn
  // uniformly from near_object_distance; the others fall uniformly in the field of view.
  double near_object_fraction = 0;
  std::array<double, 2> near_object_distance{1.0, 5.0};  // m
  std::array<double, 3> box_size{1, 1, 1};               // l, w, h of a false box, m
  // Share of the false detections placed beside an object that move with it while they last
  // (a second box on an object, say a cyclist box on a pedestrian); the others, and every
  // false box once its object has left, stand still in the world.
  double near_follow_fraction = 0;
  // Share of the near ones placed beside an object detected in the same frame (a second box on
  // a seen object, as a detector that splits one object's reflections makes) rather than beside
  // any object; 0 = beside any object.
  double near_detected_fraction = 0;
  // Ground-truth boxes of the class per frame where `rate` holds (sensor-fit: on the data it
  // fitted; 0 = not known): simulate --false-positives per-object rescales `rate` to a scene's
  // own density, so that false boxes per object stay as fitted.
  double objects_per_frame = 0;
};

// Reflections inside false boxes, when fitted apart from the true ones'. On SMURF most false
// boxes are clutter: many hold no point (pedestrians' 44 %), and most of those that do stand
// still over ground (compensated radial velocity within a few cm/s).
struct FalseDopplerModel {
  double empty_fraction = 0;   // share of false boxes holding no point (no Doppler then)
  double mean_points = 1;      // Poisson mean of reflections of the others (at least one)
  double static_sigma = 0;     // m/s spread of the compensated radial velocity of static ones
  double moving_fraction = 0;  // share of the others that move: their object's radial velocity
                               // with `sigma` when the box follows one, else N(0, moving_sigma)
  double moving_sigma = 0;     // m/s
};

// Radial velocity of radar reflections inside a detection (View-of-Delft's 4D radar).
struct DopplerModel {
  double sigma = 0.2;                  // m/s noise of the mean compensated radial velocity
  double mean_points = 5;              // Poisson mean of reflections per detection (at least one)
  double mean_rcs = 0, rcs_sigma = 0;  // dBsm
  double empty_fraction = 0;           // share of true detections whose box holds no point
  // Without it false boxes reflect as true ones do: their object's velocity or none.
  std::optional<FalseDopplerModel> false_boxes = std::nullopt;
};

struct ClassSensorModel {
  // (range m, probability) points, linearly interpolated, constant beyond the ends.
  std::vector<std::pair<double, double>> detection_probability{{0.0, 1.0}};
  double mean_miss_burst = 1;  // mean length (frames) of a run of misses; >= (1 - p) / p
  std::array<double, 3> position_sigma{0, 0, 0};  // x, y, z in the tracking frame, m
  std::array<double, 3> size_sigma{0, 0, 0};      // l, w, h, m
  double yaw_sigma = 0;                           // rad
  double yaw_flip_probability = 0;                // heading reported backwards
  ScoreDistribution true_score;
  ScoreDistribution false_score;
  FalsePositiveModel false_positives;
  std::optional<double> velocity_sigma;  // when set, detections carry (vx, vy) + noise, m/s
  std::optional<DopplerModel> doppler;   // when set, detections carry a RadarSummary
  // How the detections of one object hang together (0 = each frame drawn independently, as the
  // presets do). A track's detection probability is Phi(sqrt(1 + s^2) Phi^-1(p) + s z) with z
  // standard normal per track and s = detectability_sigma: on average p, but some objects seen
  // nearly always, others almost never.
  double detectability_sigma = 0;
  // Frame-to-frame correlation of an object's centre errors: per labelled frame, the standard
  // normal behind each of x, y, z follows an AR(1) with this coefficient (scaled by
  // position_sigma), so that a detector's offset on one object lasts.
  double position_error_correlation = 0;
  // How much a track's true scores follow its detectability z (0 = not at all): a true score is
  // the score quantile at Phi(r z + sqrt(1 - r^2) e), e standard normal per detection, so the
  // scores keep their distribution while the objects seen most often score highest.
  double score_detectability_correlation = 0;

  double detection_probability_at(double range) const;
};

// The real detection source a model was fitted to (sensor-fit): a study tuned on the model's
// simulations is then shown beside that source's results, marked "tuned on a simulation".
struct FittedOn {
  std::string dataset, detections;
  bool operator==(const FittedOn&) const = default;
};

struct SensorModel {
  std::string name = "perfect";
  std::string description;
  // The units of its scores (sensor-fit: those of the source it was fitted to); Unknown when
  // not declared (score_units_of then looks at its scores).
  ScoreUnits score_units = ScoreUnits::Unknown;
  double max_range = 50;           // m: false positives fall within this range ...
  double half_field_of_view = 60;  // ... and azimuth (degrees)
  ClassSensorModel car, pedestrian, cyclist;
  std::optional<FittedOn> fitted_on;

  // The model of a tracked class (Car, Pedestrian, Cyclist); nullptr for any other category.
  const ClassSensorModel* for_category(Category c) const;
  ClassSensorModel* for_category(Category c);
};

// The units of the model's scores: as declared, else probabilities when every score it draws
// lies in [0, 1] (the presets, a fit of SMURF), else Unknown.
ScoreUnits score_units_of(const SensorModel& model);

// "radar", "lidar" or "perfect": core/sim/sensors/<name>.json, compiled in (its README says what
// each preset is calibrated to); throws InputError for another name.
SensorModel sensor_model_preset(const std::string& name);
// In name order: lidar, perfect, radar.
std::vector<std::string> sensor_model_preset_names();

// JSON I/O. Every field is optional (defaults = the perfect sensor); unknown keys and values out
// of range throw InputError naming `file` and the JSON path.
SensorModel sensor_model_from_json(const nlohmann::json& j, const std::string& file);
nlohmann::json sensor_model_to_json(const SensorModel& model);
SensorModel read_sensor_model_file(const std::string& path);
// A preset name, or else the path of a JSON file.
SensorModel load_sensor_model(const std::string& preset_or_path);

}  // namespace motbench::sim
