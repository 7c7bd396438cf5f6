#pragma once
// Sensor fidelity: how well a sensor model stands in for real detections, measured by what
// matters — every preset tracked and evaluated on the real detections of some sequences, and on
// detections the model simulates from the same sequences' ground truth (several seeds), per
// class. `motbench sensor-fit` prints it for the model it fitted.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/data/sequence.hpp"
#include "core/datasets/dataset_profile.hpp"
#include "core/eval/protocol.hpp"
#include "core/sim/sensor_model.hpp"
#include "optim/parallel_runner.hpp"

namespace motbench {

struct FidelityRequest {
  std::span<const Sequence> sequences;  // each with detections of `source`
  SourceProfile source;                 // the real source; its parameter set runs the presets
  sim::SensorModel model;               // simulated on the sequences' ground truth
  // The dataset's evaluation (its classes are replaced by car, pedestrian, cyclist).
  EvalSettings evaluation;
  FileConvention convention = FileConvention::KittiCamera;  // the dataset's
  // Catalogue presets (each with params_for(preset, source)), in row order.
  std::vector<std::string> presets;
  std::uint64_t seed = 1;
  std::size_t seeds = 5;  // simulations per sequence; seed k of sequence i draws from stream
                          // mix_seed(mix_seed(seed, k), i)
};

// HOTA (fractions, the mean over alpha as `motbench eval` reports it) of one preset and class.
struct FidelityRow {
  std::string preset;
  Category cls = Category::Car;
  double real = 0;                // on the real detections
  std::vector<double> simulated;  // on the simulations, seed by seed
  double simulated_mean = 0;      // their mean
  double simulated_sd = 0;        // and sample standard deviation (0 for one seed)
  double difference() const { return simulated_mean - real; }
  // Where the real value falls among the simulations: the share below it, ties counting half
  // (0.5 = their median; also 0.5 without simulations). With few tracks one simulation's
  // spread dwarfs a fixed tolerance, and a faithful model puts the real value anywhere within it.
  double real_percentile() const;
};

struct FidelityTable {
  std::vector<FidelityRow> rows;  // preset by preset, classes car, pedestrian, cyclist
  std::size_t seeds = 0;
  std::uint64_t seed = 0;
};

// What a faithful model would score against the goal "every preset within `tolerance` of the
// real value": each simulation in turn stands for the real detections and is compared with the
// mean of the other simulations (leave one out), as the real value is compared with the mean of
// all. A faithful model's real run is one more such draw, so the shares below are how often it
// would meet the goal, and where the real count falls among them says whether the model is
// worse than that. Per class, over its presets.
struct FaithfulReference {
  Category cls = Category::Car;
  double tolerance = 0;             // HOTA fraction (0.03: 3 points)
  std::size_t presets = 0;          // rows of the class
  std::size_t real_within = 0;      // presets whose real value is within tolerance of the mean
  std::vector<std::size_t> within;  // per simulation k: presets whose simulation k is within
                                    // tolerance of the mean of the others
  double real_largest = 0;          // the largest |difference| of the real values
  std::vector<double> largest;      // per simulation k: its largest |difference|
  double share_all_within() const;  // simulations with every preset within
  // Simulations with at most the real count within: small when the model is unfaithful.
  double share_at_most_real() const;
};

// One FaithfulReference per class of the table (car, pedestrian, cyclist); empty with fewer than
// two seeds. Throws std::invalid_argument for a negative tolerance.
std::vector<FaithfulReference> faithful_references(const FidelityTable& table, double tolerance);

// The evaluation of a fidelity table on a dataset: the first of its profile's (leaderboard)
// evaluations that needs no image boxes, which simulated detections lack — vod: centre distance,
// d0 4 m, as `motbench eval --dataset vod`; kitti: 3D IoU. Nothing when every one needs them.
std::optional<EvalSettings> fidelity_evaluation(const DatasetProfile& profile);

// Simulates the detections (in parallel, each (seed, sequence) into its own slot) and runs every
// preset on the real and the simulated detections as one batch on the runner, so the table is
// the same for a seed whatever the number of threads. Returns nullopt when stopped. Throws
// InputError for a preset without the parameter set of the source's units (params_for), and
// when a sequence lacks the source.
std::optional<FidelityTable> measure_fidelity(const FidelityRequest& request,
                                              const RunControl& control);

// {"seed", "seeds", "score": "HOTA", "rows": [{"preset", "class", "real", "simulated_mean",
// "simulated_sd", "difference", "real_percentile", "simulated": [...]}], "faithful": [{"class",
// "tolerance", "presets", "real_within", "within": [...], "share_all_within",
// "share_at_most_real", "real_largest", "largest": [...]}]} (HOTA as fractions; "faithful" only
// with two seeds or more).
nlohmann::ordered_json fidelity_to_json(const FidelityTable& table, double tolerance = 0.03);

}  // namespace motbench
