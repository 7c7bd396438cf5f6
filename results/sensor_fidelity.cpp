#include "results/sensor_fidelity.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numeric>
#include <stdexcept>

#include "core/io/input_error.hpp"
#include "core/sim/random.hpp"
#include "core/sim/sample_statistics.hpp"
#include "core/sim/sensor_simulation.hpp"
#include "optim/scores.hpp"
#include "optim/track_and_evaluate.hpp"
#include "results/leaderboard_run.hpp"

namespace motbench {

namespace {

const std::vector<Category> kFidelityClasses(std::begin(kTrackedCategories),
                                             std::end(kTrackedCategories));

// The source name of seed k's simulation: never the real source's.
std::string simulated_source_name(const std::string& real, std::size_t k) {
  return fmt::format("{}~simulated-{}", real, k);
}

// Copies of the sequences holding the real detections and every seed's simulation of the model
// on their ground truth; nullopt when stopped.
std::optional<std::vector<Sequence>> with_simulations(const FidelityRequest& r,
                                                      const RunControl& control) {
  const std::string& real = r.source.name;
  std::vector<Sequence> out;
  for (const Sequence& in : r.sequences) {
    const auto it = in.detections.find(real);
    if (it == in.detections.end())
      throw InputError(in.name, "", "detections",
                       "sequence has no detections from source \"" + real + "\"");
    Sequence s = in;
    s.detections = {{real, it->second}};
    out.push_back(std::move(s));
  }
  const std::size_t n = out.size();
  std::vector<PerFrame<Detection>> simulated(r.seeds * n);
  RunControl quiet = control;
  quiet.progress = nullptr;
  const bool complete = run_parallel(
      simulated.size(),
      [&](std::size_t j) {
        const std::size_t k = j / n, i = j % n;
        simulated[j] = sim::simulate_detections(r.sequences[i], r.model,
                                                sim::mix_seed(sim::mix_seed(r.seed, k), i));
      },
      quiet);
  if (!complete) return std::nullopt;
  for (std::size_t j = 0; j < simulated.size(); ++j)
    out[j % n].detections[simulated_source_name(real, j / n)] = std::move(simulated[j]);
  return out;
}

double hota_of(const Evaluation& e, std::size_t class_index) {
  return scores_of(e.combined[class_index]).get(Metric::HOTA);
}

}  // namespace

std::optional<EvalSettings> fidelity_evaluation(const DatasetProfile& profile) {
  for (const EvaluationProfile& e : profile.evaluations)
    if (e.similarity != SimilarityKind::ImageIou) {
      EvalSettings s = evaluation_settings(*find_protocol(profile.protocol), e);
      s.metrics = default_metric_names();  // HOTA's; not the board's extras (sAMOTA)
      return s;
    }
  return std::nullopt;
}

std::optional<FidelityTable> measure_fidelity(const FidelityRequest& request,
                                              const RunControl& control) {
  std::vector<TrackerConfig> configs;
  for (const std::string& preset : request.presets)
    configs.push_back(load_tracker_config(preset, params_for(preset, request.source)));
  const auto sequences = with_simulations(request, control);
  if (!sequences) return std::nullopt;

  // Request 0 tracks the real detections, request 1 + k seed k's simulation.
  std::vector<RunRequest> requests;
  for (std::size_t k = 0; k <= request.seeds; ++k)
    requests.push_back(
        RunRequest{configs,
                   *sequences,
                   k == 0 ? request.source.name : simulated_source_name(request.source.name, k - 1),
                   kFidelityClasses,
                   {request.evaluation},
                   request.convention});
  const auto results = run_requests(requests, control);
  if (!results) return std::nullopt;

  FidelityTable table{{}, request.seeds, request.seed};
  for (std::size_t c = 0; c < configs.size(); ++c)
    for (std::size_t k = 0; k < kFidelityClasses.size(); ++k) {
      FidelityRow row{
          request.presets[c], kFidelityClasses[k], hota_of((*results)[0][c][0], k), {}, 0, 0};
      for (std::size_t s = 1; s < results->size(); ++s)
        row.simulated.push_back(hota_of((*results)[s][c][0], k));
      row.simulated_mean = sim::mean(row.simulated);
      row.simulated_sd = sim::sample_standard_deviation(row.simulated);
      table.rows.push_back(std::move(row));
    }
  return table;
}

double FidelityRow::real_percentile() const {
  double below = 0;
  for (double v : simulated) below += v < real ? 1.0 : v == real ? 0.5 : 0.0;
  return simulated.empty() ? 0.5 : below / static_cast<double>(simulated.size());
}

namespace {

// The share of simulations whose count of presets within the tolerance satisfies `holds`.
template <class Predicate>
double share_of_simulations(const std::vector<std::size_t>& within, Predicate holds) {
  if (within.empty()) return 0.0;
  return static_cast<double>(std::count_if(within.begin(), within.end(), holds)) /
         static_cast<double>(within.size());
}

}  // namespace

double FaithfulReference::share_all_within() const {
  return share_of_simulations(within, [&](std::size_t n) { return n == presets; });
}

double FaithfulReference::share_at_most_real() const {
  return share_of_simulations(within, [&](std::size_t n) { return n <= real_within; });
}

std::vector<FaithfulReference> faithful_references(const FidelityTable& table, double tolerance) {
  if (!(tolerance >= 0)) throw std::invalid_argument("faithful_references: negative tolerance");
  std::vector<FaithfulReference> out;
  if (table.seeds < 2) return out;
  for (Category c : kFidelityClasses) {
    FaithfulReference ref{c,
                          tolerance,
                          0,
                          0,
                          std::vector<std::size_t>(table.seeds, 0),
                          0,
                          std::vector<double>(table.seeds, 0.0)};
    const auto others = static_cast<double>(table.seeds - 1);
    for (const FidelityRow& r : table.rows) {
      if (r.cls != c || r.simulated.size() != table.seeds) continue;
      ++ref.presets;
      const double real_difference = std::abs(r.difference());
      ref.real_within += real_difference <= tolerance;
      ref.real_largest = std::max(ref.real_largest, real_difference);
      const double sum = std::accumulate(r.simulated.begin(), r.simulated.end(), 0.0);
      for (std::size_t k = 0; k < table.seeds; ++k) {
        const double d = std::abs((sum - r.simulated[k]) / others - r.simulated[k]);
        ref.within[k] += d <= tolerance;
        ref.largest[k] = std::max(ref.largest[k], d);
      }
    }
    out.push_back(std::move(ref));
  }
  return out;
}

nlohmann::ordered_json fidelity_to_json(const FidelityTable& table, double tolerance) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const FidelityRow& r : table.rows)
    rows.push_back({{"preset", r.preset},
                    {"class", category_name(r.cls)},
                    {"real", r.real},
                    {"simulated_mean", r.simulated_mean},
                    {"simulated_sd", r.simulated_sd},
                    {"difference", r.difference()},
                    {"real_percentile", r.real_percentile()},
                    {"simulated", r.simulated}});
  nlohmann::ordered_json j{
      {"score", "HOTA"}, {"seed", table.seed}, {"seeds", table.seeds}, {"rows", rows}};
  const std::vector<FaithfulReference> refs = faithful_references(table, tolerance);
  if (refs.empty()) return j;
  nlohmann::ordered_json faithful = nlohmann::ordered_json::array();
  for (const FaithfulReference& f : refs)
    faithful.push_back({{"class", category_name(f.cls)},
                        {"tolerance", f.tolerance},
                        {"presets", f.presets},
                        {"real_within", f.real_within},
                        {"within", f.within},
                        {"share_all_within", f.share_all_within()},
                        {"share_at_most_real", f.share_at_most_real()},
                        {"real_largest", f.real_largest},
                        {"largest", f.largest}});
  j["faithful"] = std::move(faithful);
  return j;
}

}  // namespace motbench
