// Pipeline search without tracking: successive halving over candidates scored by a synthetic
// function of their configuration (rung sizes and budgets as computed by hand from the formula
// in pipeline_search.hpp, survivors, records, the evaluation cache and its prefix property,
// ties), and PipelineSpace (parse errors naming the JSON path, options derived by "extends",
// the combinations it accepts and those it rejects, with the reason).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/io/input_error.hpp"
#include "core/io/json_document.hpp"
#include "optim/default_pipeline_space.hpp"
#include "optim/pipeline_search.hpp"
#include "optim/pipeline_space.hpp"
#include "robustness/robustness_support.hpp"

namespace motbench {
namespace {

using nlohmann::json;

// ---------------------------------------------------------------------------------------------
// Successive halving on a synthetic evaluator.

// Candidate i scores a_i - w_i (x - m_i)^2 at its parameter x in [0, 1] (default 0.1). Every
// constant below is a dyadic rational, so scores at the Sobol points (and ties) are exact.
struct Shape {
  double a, w, m;
};
const std::vector<Shape> kShapes = {
    {0.5, 0, 0},        // c0: 0.5 everywhere
    {0.625, 1, 0.875},  // c1: 0.484375 at x = 0.5, 0.625 at x = 0.875
    {0.5625, 1, 0.5},   // c2: 0.5625 at x = 0.5
    {0.25, 0, 0},       // c3
    {0.375, 0, 0},      // c4
    {0.484375, 0, 0},   // c5: ties c1 at rung 0
    {0.125, 0, 0},      // c6
    {0.4375, 0, 0},     // c7
    {0.0625, 0, 0},     // c8
};

double shape_value(std::size_t id, double x) {
  const Shape& s = kShapes.at(id);
  return s.a - s.w * (x - s.m) * (x - s.m);
}

std::vector<PipelineCandidate> shape_candidates() {
  const ParameterSpace space = ParameterSpace::parse(
      json::parse(
          R"({"parameters": [{"name": "x", "path": "/classes/car/x", "type": "real", "bounds": [0, 1]}]})"),
      "test-space");
  std::vector<PipelineCandidate> out;
  for (std::size_t i = 0; i < kShapes.size(); ++i) {
    PipelineCandidate c;
    c.name = "c" + std::to_string(i);
    c.components = {{"similarity", c.name}};
    c.config = {{"name", c.name}, {"classes", {{"car", {{"x", 0.1}, {"id", i}}}}}};
    c.space = space;
    out.push_back(std::move(c));
  }
  return out;
}

// The evaluator, logging the x values each candidate was evaluated at, in order.
struct ShapeEvaluator {
  std::map<std::size_t, std::vector<double>> calls;
  ConfigEvaluator evaluator() {
    return [this](const json& config) {
      const auto& car = config.at("classes").at("car");
      const auto id = car.at("id").get<std::size_t>();
      const double x = car.at("x").get<double>();
      calls[id].push_back(x);
      const double f = shape_value(id, x);
      // Only HOTA ranks: the other metrics disagree with it.
      return Scores{{f, 1 - f, 0.5, -f, 0}, {}};
    };
  }
  std::size_t total() const {
    std::size_t n = 0;
    for (const auto& [id, xs] : calls) n += xs.size();
    return n;
  }
};

// Plain (unshifted) Sobol points: seed 0.
PipelineSearchSettings sobol_settings(std::size_t budget) {
  PipelineSearchSettings s;
  s.max_evaluations = budget;
  s.eta = 3;
  s.finalists = 1;
  s.study.algorithm = "SOBOL";
  s.study.seed = 0;
  return s;
}

// The first points of the plain one-dimensional Sobol sequence (van der Corput in Gray-code
// order), worked out by hand: x_n = x_{n-1} xor 2^-c, c the lowest zero bit of n - 1.
const std::vector<double> kSobol = {0,     0.5,   0.75,   0.25,   0.375,  0.875,
                                    0.625, 0.125, 0.1875, 0.6875, 0.9375, 0.4375};

TEST(RungBudgets, EachRungSpendsAboutTheSameShare) {
  PipelineSearchSettings s;
  s.eta = 3;
  s.finalists = 1;
  // 9 -> 3 -> 1: three rungs of 90 / 3 = 30 evaluations: floor(30 / 9) = 3, then
  // 3 + floor(30 / 3) = 13, then 13 + 30 = 43 per candidate (27 + 30 + 30 = 87 <= 90).
  s.max_evaluations = 90;
  EXPECT_EQ(rung_budgets(9, s), (std::vector<std::size_t>{3, 13, 43}));
  // 45: shares of 15: floor(15 / 9) = 1, 1 + 5 = 6, 6 + 15 = 21.
  s.max_evaluations = 45;
  EXPECT_EQ(rung_budgets(9, s), (std::vector<std::size_t>{1, 6, 21}));
  // A budget below the candidates still gives each its own configuration: shares of 10 / 3:
  // floor(0.37) = 0 -> 1, 1 + floor(1.11) = 2, 2 + floor(3.33) = 5.
  s.max_evaluations = 10;
  EXPECT_EQ(rung_budgets(9, s), (std::vector<std::size_t>{1, 2, 5}));
  // 10 candidates, 3 finalists: 10 -> 4 -> 2 (stops at <= 3); shares of 100 / 3 = 33.3:
  // floor(3.33) = 3, 3 + floor(8.33) = 11, 11 + floor(16.7) = 27.
  s.max_evaluations = 100;
  s.finalists = 3;
  EXPECT_EQ(rung_budgets(10, s), (std::vector<std::size_t>{3, 11, 27}));
  // No more candidates than finalists: one rung with the whole budget split between them.
  EXPECT_EQ(rung_budgets(2, s), (std::vector<std::size_t>{50}));
  EXPECT_TRUE(rung_budgets(0, s).empty());
}

TEST(RungBudgets, EtaBelowTwoIsRejected) {
  // eta 1 kept every candidate in every rung (an endless loop), eta 0 divided by zero.
  PipelineSearchSettings s;
  for (std::size_t eta : {0u, 1u}) {
    s.eta = eta;
    EXPECT_THROW(rung_budgets(9, s), std::invalid_argument) << eta;
    EvaluationCache cache;
    ShapeEvaluator f;
    EXPECT_THROW(run_pipeline_search(shape_candidates(), s, "train", cache, f.evaluator()),
                 std::invalid_argument)
        << eta;
    EXPECT_EQ(f.total(), 0u);
  }
}

TEST(PipelineSearch, SuccessiveHalvingKeepsTheBestOfEachRung) {
  const auto candidates = shape_candidates();
  EvaluationCache cache;
  ShapeEvaluator f;
  const PipelineSearchResult r =
      run_pipeline_search(candidates, sobol_settings(90), "train", cache, f.evaluator());

  ASSERT_EQ(r.rungs.size(), 3u);
  EXPECT_EQ(r.rungs[0].budget, 3u);
  EXPECT_EQ(r.rungs[0].candidates, 9u);
  EXPECT_EQ(r.rungs[1].budget, 13u);
  EXPECT_EQ(r.rungs[1].candidates, 3u);
  EXPECT_EQ(r.rungs[2].budget, 43u);
  EXPECT_EQ(r.rungs[2].candidates, 1u);

  // Rung 0 (x = 0.1, 0, 0.5): c2 0.5625, c0 0.5, c1 = c5 = 0.484375 (c1 kept: the earlier),
  // c7 0.4375, ... Rung 1 (12 Sobol points, 0.875 among them): c1 0.625 > c2 0.5625 > c0 0.5.
  EXPECT_EQ(r.finalists, (std::vector<std::size_t>{1}));
  const std::vector<std::size_t> rung = {1, 2, 1, 0, 0, 0, 0, 0, 0};
  const std::vector<std::size_t> evaluations = {13, 43, 13, 3, 3, 3, 3, 3, 3};
  const std::vector<double> objective = {0.5,      0.625, 0.5625, 0.25,  0.375,
                                         0.484375, 0.125, 0.4375, 0.0625};
  ASSERT_EQ(r.records.size(), 9u);
  for (std::size_t i = 0; i < 9; ++i) {
    const CandidateRecord& c = r.records[i];
    EXPECT_EQ(c.rung, rung[i]) << i;
    EXPECT_EQ(c.evaluations, evaluations[i]) << i;
    EXPECT_EQ(c.objective, objective[i]) << i;
    EXPECT_EQ(c.scores.get(Metric::HOTA), objective[i]) << i;
    EXPECT_EQ(c.scores.get(Metric::DetA), 1 - objective[i]) << i;
    EXPECT_EQ(c.defaults, (std::vector<double>{0.1})) << i;
    // Evaluated exactly at its defaults, then at the first budget - 1 Sobol points.
    ASSERT_EQ(f.calls[i].size(), evaluations[i]) << i;
    EXPECT_EQ(f.calls[i][0], 0.1) << i;
    for (std::size_t k = 1; k < evaluations[i] && k <= kSobol.size(); ++k)
      EXPECT_EQ(f.calls[i][k], kSobol[k - 1]) << i << " " << k;
  }
  EXPECT_EQ(r.evaluations, 13u + 43 + 13 + 6 * 3);  // 87
  EXPECT_EQ(cache.fresh_evaluations(), 87u);
  EXPECT_EQ(f.total(), 87u);

  // The constant ones never beat their defaults; c1 and c2 found their optimum.
  EXPECT_TRUE(r.records[0].best_is_default);
  EXPECT_TRUE(r.records[5].best_is_default);
  EXPECT_EQ(r.records[0].config, candidates[0].config);
  EXPECT_FALSE(r.records[1].best_is_default);
  EXPECT_EQ(r.records[1].values, (std::vector<double>{0.875}));
  EXPECT_EQ(r.records[1].config["classes"]["car"]["x"].get<double>(), 0.875);
  EXPECT_EQ(r.records[1].config["classes"]["car"]["id"], 1);
  EXPECT_FALSE(r.records[2].best_is_default);
  EXPECT_EQ(r.records[2].values, (std::vector<double>{0.5}));

  // The same search again on the same cache evaluates nothing and gives the same result.
  const PipelineSearchResult again =
      run_pipeline_search(candidates, sobol_settings(90), "train", cache, f.evaluator());
  EXPECT_EQ(cache.fresh_evaluations(), 87u);
  EXPECT_EQ(f.total(), 87u);
  EXPECT_EQ(again.finalists, r.finalists);
  EXPECT_EQ(again.evaluations, r.evaluations);
  for (std::size_t i = 0; i < 9; ++i) {
    EXPECT_EQ(again.records[i].objective, r.records[i].objective) << i;
    EXPECT_EQ(again.records[i].rung, r.records[i].rung) << i;
    EXPECT_EQ(again.records[i].config, r.records[i].config) << i;
  }
  // Another stage is another cache: everything is evaluated again.
  (void)run_pipeline_search(candidates, sobol_settings(90), "fold-1/train", cache, f.evaluator());
  EXPECT_EQ(cache.fresh_evaluations(), 174u);
}

TEST(PipelineSearch, ALargerBudgetReusesTheEvaluationsOfASmallerOne) {
  const auto candidates = shape_candidates();
  EvaluationCache shared;
  ShapeEvaluator f;
  // Budget 45: rungs 1, 6, 21. Rung 0 sees only the defaults (x = 0.1): c0 0.5, c5 0.484375,
  // c7 0.4375 go on (c2 scores 0.4025 there); rung 1 keeps c0 (all three are constant).
  const PipelineSearchResult small =
      run_pipeline_search(candidates, sobol_settings(45), "train", shared, f.evaluator());
  EXPECT_EQ(small.finalists, (std::vector<std::size_t>{0}));
  EXPECT_EQ(small.records[0].evaluations, 21u);
  EXPECT_EQ(small.records[5].evaluations, 6u);
  EXPECT_EQ(small.records[7].evaluations, 6u);
  EXPECT_EQ(small.records[1].evaluations, 1u);
  EXPECT_EQ(small.evaluations, 21u + 6 + 6 + 6 * 1);  // 39
  EXPECT_EQ(shared.fresh_evaluations(), 39u);

  // Budget 90 (rungs 3, 13, 43) on top: each candidate's points are a prefix of the longer
  // list, so min(small, large) of them are found: c0 13, c5 3, c7 3, the six others 1 each = 25
  // of the 87, and 62 are new.
  const PipelineSearchResult large =
      run_pipeline_search(candidates, sobol_settings(90), "train", shared, f.evaluator());
  EXPECT_EQ(shared.fresh_evaluations(), 39u + 62);
  EXPECT_EQ(f.total(), 39u + 62);

  // The same as on an empty cache.
  EvaluationCache fresh;
  ShapeEvaluator g;
  const PipelineSearchResult alone =
      run_pipeline_search(candidates, sobol_settings(90), "train", fresh, g.evaluator());
  EXPECT_EQ(fresh.fresh_evaluations(), 87u);
  EXPECT_EQ(large.finalists, alone.finalists);
  EXPECT_EQ(large.evaluations, alone.evaluations);
  for (std::size_t i = 0; i < 9; ++i) {
    EXPECT_EQ(large.records[i].objective, alone.records[i].objective) << i;
    EXPECT_EQ(large.records[i].evaluations, alone.records[i].evaluations) << i;
    EXPECT_EQ(large.records[i].values, alone.records[i].values) << i;
  }
}

TEST(PipelineSearch, EqualScoresKeepTheCandidateOrder) {
  // Five candidates scoring the same everywhere, eta 2: 5 -> 3 -> 2 -> 1, always the first.
  auto candidates = shape_candidates();
  candidates.resize(5);
  for (auto& c : candidates) c.config["classes"]["car"]["id"] = 0;  // c0's constant 0.5
  PipelineSearchSettings s = sobol_settings(40);
  s.eta = 2;
  EvaluationCache cache;
  ShapeEvaluator f;
  const PipelineSearchResult r = run_pipeline_search(candidates, s, "train", cache, f.evaluator());
  ASSERT_EQ(r.rungs.size(), 4u);
  EXPECT_EQ(r.rungs[1].candidates, 3u);
  EXPECT_EQ(r.rungs[2].candidates, 2u);
  EXPECT_EQ(r.rungs[3].candidates, 1u);
  EXPECT_EQ(r.finalists, (std::vector<std::size_t>{0}));
  const std::vector<std::size_t> rung = {3, 2, 1, 0, 0};
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(r.records[i].rung, rung[i]) << i;

  // One better candidate at the end of the list goes through every rung instead.
  candidates[4].config["classes"]["car"]["id"] = 2;  // c2's 0.5625 at its default x = 0.5
  candidates[4].config["classes"]["car"]["x"] = 0.5;
  EvaluationCache other;
  const PipelineSearchResult b = run_pipeline_search(candidates, s, "train", other, f.evaluator());
  EXPECT_EQ(b.finalists, (std::vector<std::size_t>{4}));
  EXPECT_EQ(b.records[4].rung, 3u);
  EXPECT_EQ(b.records[0].rung, 2u);  // c0 still ahead of c1 and c2 by order
  EXPECT_EQ(b.records[1].rung, 1u);
}

TEST(PipelineSearch, ACandidateWithoutParametersIsEvaluatedOnce) {
  auto candidates = shape_candidates();
  candidates.resize(2);
  candidates[1].space = ParameterSpace();
  candidates[1].config["classes"]["car"]["id"] = 2;  // 0.5625 - 0.4^2 = 0.4025 at x = 0.1
  PipelineSearchSettings s = sobol_settings(20);
  s.finalists = 2;  // one rung of 20 / 2 = 10 each
  EvaluationCache cache;
  ShapeEvaluator f;
  const PipelineSearchResult r = run_pipeline_search(candidates, s, "train", cache, f.evaluator());
  ASSERT_EQ(r.rungs.size(), 1u);
  EXPECT_EQ(r.rungs[0].budget, 10u);
  EXPECT_EQ(r.records[0].evaluations, 10u);
  EXPECT_EQ(r.records[1].evaluations, 1u);
  EXPECT_TRUE(r.records[1].values.empty());
  EXPECT_EQ(r.evaluations, 11u);
  EXPECT_EQ(r.finalists, (std::vector<std::size_t>{0, 1}));  // 0.5 > 0.4025
}

// ---------------------------------------------------------------------------------------------
// PipelineSpace.

// Two options in each of four stages, with requirements between preprocessing and life.
json small_catalogue(bool mahalanobis_requires_cv) {
  json j = json::parse(R"({
    "description": "test catalogue",
    "fixed": {"gate": true, "ego_motion": false},
    "stages": {
      "preprocessing": [
        {"name": "threshold", "set": {"preprocessing": [{"type": "score_threshold", "min_score": 0.2}]},
         "parameters": [{"name": "min_score", "path": "/preprocessing/0/min_score", "type": "real", "bounds": [0, 0.9]}]},
        {"name": "nms_secondary", "requires": {"life": ["two_stage"]},
         "set": {"preprocessing": [{"type": "nms", "iou_threshold": 0.1},
                                   {"type": "secondary_candidates", "min_score": 0.0},
                                   {"type": "score_threshold", "min_score": 0.3}]}}
      ],
      "prediction": [
        {"name": "cv", "set": {"prediction": {"type": "constant_velocity"}}},
        {"name": "zero_velocity", "set": {"prediction": {"type": "detection_velocity", "velocity": "zero"}}}
      ],
      "similarity": [
        {"name": "center_distance_3d", "set": {"similarity": {"type": "center_distance_3d", "threshold": 2}},
         "parameters": [{"name": "max_distance", "path": "/similarity/threshold", "type": "real", "bounds": [0.3, 5]}]},
        {"name": "mahalanobis", "set": {"similarity": {"type": "mahalanobis", "threshold": 11}},
         "parameters": [{"path": "/similarity/threshold", "type": "real", "bounds": [1, 30]}]}
      ],
      "association": [{"name": "hungarian", "set": {"association": {"type": "hungarian"}}}],
      "life": [
        {"name": "count", "requires": {"preprocessing": ["threshold"]},
         "set": {"life": {"type": "count", "min_hits": 3, "max_age": 3}},
         "parameters": [{"name": "min_hits", "path": "/life/min_hits", "type": "integer", "bounds": [1, 6]}]},
        {"name": "two_stage", "requires": {"preprocessing": ["nms_secondary"]},
         "set": {"life": {"type": "two_stage", "min_hits": 3, "max_age": 2, "report_tentative": true},
                 "secondary_association": {"similarity": {"type": "giou_3d", "threshold": -0.5},
                                           "association": {"type": "per_track_best"}}}}
      ],
      "report": [{"name": "every_row", "set": {}}]
    }
  })");
  if (mahalanobis_requires_cv) j["stages"]["similarity"][1]["requires"] = {{"prediction", {"cv"}}};
  return j;
}

const std::string kName = "test-pipelines.json";

void expect_parse_error(const json& j, const std::string& where, const std::string& field,
                        const std::string& text) {
  test::expect_named_error([&] { (void)PipelineSpace::parse(j, kName); }, kName, where, field,
                           text);
}

TEST(PipelineSpaceParse, ErrorsNameTheJsonPath) {
  json j = small_catalogue(false);
  j["stages"]["life"][0]["paramters"] = json::array();
  expect_parse_error(j, "/stages/life/0/paramters", "paramters", "unknown key");

  j = small_catalogue(false);
  j["stage"] = json::object();
  expect_parse_error(j, "/stage", "stage", "unknown key");

  j = small_catalogue(false);
  j["stages"]["tracking"] = json::array();
  expect_parse_error(j, "/stages/tracking", "tracking", "unknown key");

  j = small_catalogue(false);
  j["stages"].erase("report");
  expect_parse_error(j, "/stages/report", "report", "missing");

  j = small_catalogue(false);
  j["stages"]["association"] = json::array();
  expect_parse_error(j, "/stages/association", "association", "non-empty array");

  j = small_catalogue(false);
  j["stages"]["prediction"][1].erase("set");
  expect_parse_error(j, "/stages/prediction/1", "set", "missing");

  j = small_catalogue(false);
  j["stages"]["prediction"][1]["name"] = "";
  expect_parse_error(j, "/stages/prediction/1", "name", "non-empty string");

  j = small_catalogue(false);
  j["stages"]["prediction"][1]["parameters"] = json::object();
  expect_parse_error(j, "/stages/prediction/1/parameters", "parameters", "not an array");
}

TEST(PipelineSpaceParse, BadRequirementsNameTheJsonPath) {
  json j = small_catalogue(false);
  j["stages"]["similarity"][1]["requires"] = {{"motion", {"cv"}}};
  expect_parse_error(j, "/stages/similarity/1/requires/motion", "motion", "unknown stage");

  j["stages"]["similarity"][1]["requires"] = {{"prediction", json::array()}};
  expect_parse_error(j, "/stages/similarity/1/requires/prediction", "prediction",
                     "non-empty array");

  j["stages"]["similarity"][1]["requires"] = {{"prediction", {1}}};
  expect_parse_error(j, "/stages/similarity/1/requires/prediction", "prediction",
                     "option names are strings");

  j["stages"]["similarity"][1]["requires"] = json::array();
  expect_parse_error(j, "/stages/similarity/1/requires", "requires", "not an object");

  // A requirement naming no option of that stage (a typo) rejected every combination holding
  // the option, silently.
  j = small_catalogue(false);
  j["stages"]["preprocessing"][1]["requires"] = {{"life", {"two_stag"}}};
  expect_parse_error(j, "/stages/preprocessing/1/requires/life", "life",
                     "no life option named 'two_stag'");

  // Nor can an option require its own stage (it could only ever reject itself).
  j = small_catalogue(false);
  j["stages"]["life"][1]["requires"] = {{"life", {"count"}}};
  expect_parse_error(j, "/stages/life/1/requires/life", "life", "its own stage");
}

TEST(PipelineSpaceParse, DuplicateOptionNamesAreRejected) {
  // Candidates are named by their options, and their evaluations cached under that name: two
  // options of one stage with the same name would share scores.
  json j = small_catalogue(false);
  j["stages"]["prediction"][1]["name"] = "cv";
  expect_parse_error(j, "/stages/prediction/1/name", "name", "duplicate prediction option 'cv'");
  // The same name in two stages is fine.
  j = small_catalogue(false);
  j["stages"]["association"][0]["name"] = "cv";
  EXPECT_EQ(PipelineSpace::parse(j, kName).options().size(), 10u);
}

TEST(PipelineSpaceParse, ReadsOptionsInStageAndFileOrder) {
  const PipelineSpace s = PipelineSpace::parse(small_catalogue(true), kName);
  EXPECT_EQ(s.source(), kName);
  EXPECT_EQ(s.fixed(), json::parse(R"({"gate": true, "ego_motion": false})"));
  std::vector<std::string> names;
  for (const StageOption& o : s.options()) names.push_back(o.stage + "/" + o.name);
  EXPECT_EQ(names, (std::vector<std::string>{
                       "preprocessing/threshold", "preprocessing/nms_secondary", "prediction/cv",
                       "prediction/zero_velocity", "similarity/center_distance_3d",
                       "similarity/mahalanobis", "association/hungarian", "life/count",
                       "life/two_stage", "report/every_row"}));
  EXPECT_EQ(s.options()[5].requires_options,
            (std::map<std::string, std::vector<std::string>>{{"prediction", {"cv"}}}));
  EXPECT_EQ(s.options()[0].parameters.size(), 1u);
  EXPECT_TRUE(s.options()[1].parameters.empty());
}

// small_catalogue(true) with derived options: a similarity replacing its base's unnamed
// parameter and adding a requirement, a life cycle merging nested keys and removing one, and a
// chain written before its base (count_short extends count_long extends count).
json derived_catalogue() {
  json j = small_catalogue(true);
  j["stages"]["similarity"].push_back(json::parse(R"({"name": "mahalanobis_wide",
    "extends": "mahalanobis", "description": "a wider gate",
    "set": {"similarity": {"threshold": 20}},
    "parameters": [{"path": "/similarity/threshold", "type": "real", "bounds": [1, 50]},
                   {"name": "extra", "path": "/similarity/extra", "type": "real", "bounds": [0, 1], "absent": 0.5}],
    "requires": {"life": ["count"]}})"));
  j["stages"]["life"].push_back(json::parse(R"({"name": "two_stage_iou", "extends": "two_stage",
    "set": {"life": {"max_age": 5, "report_tentative": null},
            "secondary_association": {"similarity": {"type": "iou_3d"}}}})"));
  j["stages"]["life"].push_back(json::parse(R"({"name": "count_short", "extends": "count_long",
    "set": {"life": {"max_age": 1}}})"));
  j["stages"]["life"].push_back(json::parse(R"({"name": "count_long", "extends": "count",
    "set": {"life": {"max_age": 9}},
    "parameters": [{"name": "max_age", "path": "/life/max_age", "type": "integer", "bounds": [1, 20]},
                   {"name": "min_hits", "path": "/life/min_hits", "type": "integer", "bounds": [2, 4]}]})"));
  return j;
}

const StageOption& option_named(const PipelineSpace& s, const std::string& stage,
                                const std::string& name) {
  for (const StageOption& o : s.options())
    if (o.stage == stage && o.name == name) return o;
  throw std::logic_error("no " + stage + " option " + name);
}

TEST(PipelineSpaceParse, ADerivedOptionIsItsBaseMergedWithItsOwnKeys) {
  const PipelineSpace s = PipelineSpace::parse(derived_catalogue(), kName);
  ASSERT_EQ(s.options().size(), 14u);
  EXPECT_EQ(s.options()[6].name, "mahalanobis_wide");  // in file order, after its stage's others
  const StageOption& wide = option_named(s, "similarity", "mahalanobis_wide");
  EXPECT_EQ(wide.set, json::parse(R"({"similarity": {"type": "mahalanobis", "threshold": 20}})"));
  // The unnamed parameter with the base's path replaces it in place; "extra" comes after.
  EXPECT_EQ(json(wide.parameters), json::parse(R"([
    {"path": "/similarity/threshold", "type": "real", "bounds": [1, 50]},
    {"name": "extra", "path": "/similarity/extra", "type": "real", "bounds": [0, 1], "absent": 0.5}])"));
  // The base's requirement kept, a requirement on another stage added.
  EXPECT_EQ(wide.requires_options, (std::map<std::string, std::vector<std::string>>{
                                       {"prediction", {"cv"}}, {"life", {"count"}}}));

  // Objects merge key by key at any depth; null removes a key of the base.
  const StageOption& iou = option_named(s, "life", "two_stage_iou");
  EXPECT_EQ(iou.set, json::parse(R"({"life": {"type": "two_stage", "min_hits": 3, "max_age": 5},
    "secondary_association": {"similarity": {"type": "iou_3d", "threshold": -0.5},
                              "association": {"type": "per_track_best"}}})"));
  EXPECT_TRUE(iou.parameters.empty());
  EXPECT_EQ(
      iou.requires_options,
      (std::map<std::string, std::vector<std::string>>{{"preprocessing", {"nms_secondary"}}}));

  // A named parameter replaces the base's of that name in place; the chain resolves base first
  // whatever the file order.
  const StageOption& count_long = option_named(s, "life", "count_long");
  EXPECT_EQ(count_long.set,
            json::parse(R"({"life": {"type": "count", "min_hits": 3, "max_age": 9}})"));
  const json long_parameters = json::parse(R"([
    {"name": "min_hits", "path": "/life/min_hits", "type": "integer", "bounds": [2, 4]},
    {"name": "max_age", "path": "/life/max_age", "type": "integer", "bounds": [1, 20]}])");
  EXPECT_EQ(json(count_long.parameters), long_parameters);
  const StageOption& count_short = option_named(s, "life", "count_short");
  EXPECT_EQ(count_short.set,
            json::parse(R"({"life": {"type": "count", "min_hits": 3, "max_age": 1}})"));
  EXPECT_EQ(json(count_short.parameters), long_parameters);
  EXPECT_EQ(count_short.requires_options,
            (std::map<std::string, std::vector<std::string>>{{"preprocessing", {"threshold"}}}));
  // The base is unchanged.
  EXPECT_EQ(option_named(s, "life", "count").set,
            json::parse(R"({"life": {"type": "count", "min_hits": 3, "max_age": 3}})"));
  EXPECT_EQ(option_named(s, "life", "count").parameters.size(), 1u);
}

const PipelineCandidate& candidate_named(const std::vector<PipelineCandidate>& candidates,
                                         const std::string& name) {
  for (const PipelineCandidate& c : candidates)
    if (c.name == name) return c;
  throw std::logic_error("no candidate " + name);
}

std::vector<std::string> parameter_names(const ParameterSpace& space) {
  std::vector<std::string> names;
  for (const Parameter& p : space.parameters()) names.push_back(p.name);
  return names;
}

TEST(PipelineSpaceCombinations, DerivedOptionsCombineLikeWrittenOnes) {
  // 2 x 2 x 3 x 1 x 5 x 1 = 60. Preprocessing/life pairs meeting the requirements: threshold
  // with count, count_short or count_long, nms_secondary with two_stage (two_stage_iou inherits
  // the need of nms_secondary, which needs two_stage). Prediction/similarity pairs:
  // center_distance_3d with either prediction and mahalanobis with cv (3), with life count
  // also mahalanobis_wide with cv: 4 x 3 + 1 = 13.
  const PipelineSpace s = PipelineSpace::parse(derived_catalogue(), kName);
  std::vector<RejectedCombination> rejected;
  const auto accepted = s.combinations("car", &rejected);
  EXPECT_EQ(accepted.size(), 13u);
  EXPECT_EQ(rejected.size(), 60u - 13);
  const auto refused = std::find_if(rejected.begin(), rejected.end(), [](const auto& r) {
    return r.name == "threshold+cv+mahalanobis_wide+hungarian+count_short+every_row";
  });
  ASSERT_NE(refused, rejected.end());
  EXPECT_EQ(refused->reason, "similarity mahalanobis_wide needs life count");

  const PipelineCandidate& wide =
      candidate_named(accepted, "threshold+cv+mahalanobis_wide+hungarian+count+every_row");
  EXPECT_EQ(wide.config["classes"]["car"]["similarity"],
            json::parse(R"({"type": "mahalanobis", "threshold": 20})"));
  // The inherited unnamed parameter is named by the derived option.
  EXPECT_EQ(parameter_names(wide.space),
            (std::vector<std::string>{"min_score", "mahalanobis_wide/similarity/threshold", "extra",
                                      "min_hits"}));
  EXPECT_EQ(wide.space.read(wide.config), (std::vector<double>{0.2, 20, 0.5, 3}));

  const PipelineCandidate& chain =
      candidate_named(accepted, "threshold+cv+center_distance_3d+hungarian+count_short+every_row");
  EXPECT_EQ(chain.config["classes"]["car"]["life"],
            json::parse(R"({"type": "count", "min_hits": 3, "max_age": 1})"));
  EXPECT_EQ(parameter_names(chain.space),
            (std::vector<std::string>{"min_score", "max_distance", "min_hits", "max_age"}));
  EXPECT_EQ(chain.space.read(chain.config), (std::vector<double>{0.2, 2, 3, 1}));
}

TEST(PipelineSpaceParse, BadExtendsNameTheJsonPath) {
  const auto with_life = [](const std::vector<json>& added) {
    json j = small_catalogue(false);
    for (const json& o : added) j["stages"]["life"].push_back(o);
    return j;
  };
  expect_parse_error(with_life({{{"name", "x"}, {"extends", "cont"}}}), "/stages/life/2/extends",
                     "extends", "no life option named 'cont'");
  expect_parse_error(with_life({{{"name", "x"}, {"extends", "cv"}}}), "/stages/life/2/extends",
                     "extends",
                     "'cv' is a prediction option; an option extends one of its own stage (life)");
  expect_parse_error(with_life({{{"name", "x"}, {"extends", "x"}}}), "/stages/life/2/extends",
                     "extends", "an option cannot extend itself");
  expect_parse_error(with_life({{{"name", "x"}, {"extends", 3}}}), "/stages/life/2/extends",
                     "extends", "not a non-empty option name");
  expect_parse_error(with_life({{{"name", "x"}, {"extends", "count"}, {"set", json::array()}}}),
                     "/stages/life/2", "set", "not an object");
  // A cycle is reported at its first option in file order, not at one only leading into it.
  expect_parse_error(
      with_life({{{"name", "a"}, {"extends", "b"}}, {{"name", "b"}, {"extends", "a"}}}),
      "/stages/life/2/extends", "extends", "a cycle: a -> b -> a");
  expect_parse_error(with_life({{{"name", "lead"}, {"extends", "p"}},
                                {{"name", "p"}, {"extends", "q"}},
                                {{"name", "q"}, {"extends", "p"}}}),
                     "/stages/life/3/extends", "extends", "a cycle: p -> q -> p");
}

// vod-smurf's cv_doppler as it was written out before "extends": cv's keys and parameters with
// the Doppler measurement and its variance.
const char* const kCvDopplerWrittenOut = R"({"name": "cv_doppler",
  "set": {"prediction": {"type": "constant_velocity", "reference_point": "centre",
    "time_unit": 0.1, "heading_correction": true,
    "initial_variance": [10, 10, 10, 10, 10, 10, 10, 10000, 10000, 10000],
    "process_variance": [1, 1, 1, 1, 1, 1, 1, 0.01, 0.01, 0.01],
    "measurement_variance": 1, "doppler": {"velocity": "relative"}}},
  "parameters": [
    {"name": "measurement_noise", "path": "/prediction/measurement_variance", "type": "log-real", "bounds": [0.05, 50]},
    {"name": "velocity_noise", "path": "/prediction/process_variance/7", "type": "log-real", "bounds": [0.0001, 10]},
    {"name": "initial_velocity_variance", "path": "/prediction/initial_variance/7", "type": "log-real", "bounds": [1, 100000]},
    {"name": "doppler_variance", "path": "/prediction/doppler/variance", "type": "log-real", "bounds": [0.01, 10], "absent": 0.25}]})";

json embedded_vod_smurf() {
  for (const EmbeddedFile& f : embedded_pipeline_space_files())
    if (f.path == "vod-smurf.json") return parse_json_document(std::string(f.path), f.content);
  throw std::logic_error("vod-smurf.json is not embedded");
}

void expect_same_combinations(const PipelineSpace& a, const PipelineSpace& b,
                              const std::string& cls) {
  std::vector<RejectedCombination> rejected_a, rejected_b;
  const auto accepted_a = a.combinations(cls, &rejected_a);
  const auto accepted_b = b.combinations(cls, &rejected_b);
  ASSERT_EQ(accepted_a.size(), 2169u) << cls;
  ASSERT_EQ(accepted_b.size(), 2169u) << cls;
  ASSERT_EQ(rejected_a.size(), 4860u - 2169) << cls;
  ASSERT_EQ(rejected_b.size(), 4860u - 2169) << cls;
  for (std::size_t i = 0; i < accepted_a.size(); ++i) {
    EXPECT_EQ(accepted_a[i].name, accepted_b[i].name);
    EXPECT_EQ(accepted_a[i].components, accepted_b[i].components);
    EXPECT_EQ(accepted_a[i].config, accepted_b[i].config) << accepted_a[i].name;
    EXPECT_EQ(accepted_a[i].space.to_json(), accepted_b[i].space.to_json()) << accepted_a[i].name;
  }
  for (std::size_t i = 0; i < rejected_a.size(); ++i) {
    EXPECT_EQ(rejected_a[i].name, rejected_b[i].name);
    EXPECT_EQ(rejected_a[i].reason, rejected_b[i].reason);
  }
}

TEST(PipelineSpaceCombinations, VodSmurfCvDopplerByExtendsIsTheCopyItReplaced) {
  json shipped = embedded_vod_smurf();
  ASSERT_EQ(shipped["stages"]["prediction"][1].value("extends", ""), "cv");  // it does use it
  json written_out = shipped;
  written_out["stages"]["prediction"][1] = json::parse(kCvDopplerWrittenOut);
  const PipelineSpace a = PipelineSpace::parse(shipped, "vod-smurf.json");
  const PipelineSpace b = PipelineSpace::parse(written_out, "vod-smurf.json");
  EXPECT_EQ(a.fixed(), b.fixed());
  ASSERT_EQ(a.options().size(), 27u);
  ASSERT_EQ(b.options().size(), 27u);
  for (std::size_t i = 0; i < a.options().size(); ++i) {
    const StageOption &x = a.options()[i], &y = b.options()[i];
    EXPECT_EQ(x.stage + "/" + x.name, y.stage + "/" + y.name);
    EXPECT_EQ(x.set, y.set) << x.name;
    EXPECT_EQ(json(x.parameters), json(y.parameters)) << x.name;
    EXPECT_EQ(x.requires_options, y.requires_options) << x.name;
  }
  for (const std::string cls : {"car", "pedestrian", "cyclist"})
    expect_same_combinations(a, b, cls);
}

std::size_t count_reason(const std::vector<RejectedCombination>& rejected,
                         const std::string& text) {
  return static_cast<std::size_t>(std::count_if(
      rejected.begin(), rejected.end(),
      [&](const RejectedCombination& r) { return r.reason.find(text) != std::string::npos; }));
}

TEST(PipelineSpaceCombinations, RejectsWhatCannotWorkWithTheReason) {
  // 2 x 2 x 2 x 1 x 2 x 1 = 16 combinations. Of the 4 preprocessing/life pairs only
  // (threshold, count) and (nms_secondary, two_stage) meet the requirements; of the 4
  // prediction/similarity pairs zero_velocity + mahalanobis does not build (no covariance).
  // Accepted: 2 x 3 = 6. Rejected (requirements are checked before the factory): threshold +
  // two_stage 4 times and nms_secondary + count 4 times by a requirement, zero_velocity +
  // mahalanobis with the 2 valid pairs by the tracker factory: 10.
  const PipelineSpace s = PipelineSpace::parse(small_catalogue(false), kName);
  std::vector<RejectedCombination> rejected;
  const auto accepted = s.combinations("car", &rejected);
  ASSERT_EQ(accepted.size(), 6u);
  ASSERT_EQ(rejected.size(), 10u);
  EXPECT_EQ(count_reason(rejected, "life two_stage needs preprocessing nms_secondary"), 4u);
  EXPECT_EQ(count_reason(rejected, "preprocessing nms_secondary needs life two_stage"), 4u);
  EXPECT_EQ(count_reason(rejected, "mahalanobis needs a Kalman motion model"), 2u);
  EXPECT_EQ(rejected[0].name, "threshold+cv+center_distance_3d+hungarian+two_stage+every_row");
  EXPECT_EQ(rejected[0].reason, "life two_stage needs preprocessing nms_secondary");
  EXPECT_EQ(rejected[3].name, "threshold+zero_velocity+mahalanobis+hungarian+count+every_row");
  // The factory's error names the layer (the catalogue and the combination) and the JSON path.
  EXPECT_NE(rejected[3].reason.find(kName + " (" + rejected[3].name + ")"), std::string::npos)
      << rejected[3].reason;
  EXPECT_NE(rejected[3].reason.find("/classes/car/similarity"), std::string::npos)
      << rejected[3].reason;
  EXPECT_EQ(rejected[9].name,
            "nms_secondary+zero_velocity+mahalanobis+hungarian+two_stage+every_row");
  EXPECT_NE(rejected[9].reason.find("mahalanobis needs a Kalman motion model"), std::string::npos);

  // Accepted, in stage order with the last stage varying fastest.
  std::vector<std::string> names;
  for (const auto& c : accepted) names.push_back(c.name);
  EXPECT_EQ(names, (std::vector<std::string>{
                       "threshold+cv+center_distance_3d+hungarian+count+every_row",
                       "threshold+cv+mahalanobis+hungarian+count+every_row",
                       "threshold+zero_velocity+center_distance_3d+hungarian+count+every_row",
                       "nms_secondary+cv+center_distance_3d+hungarian+two_stage+every_row",
                       "nms_secondary+cv+mahalanobis+hungarian+two_stage+every_row",
                       "nms_secondary+zero_velocity+center_distance_3d+hungarian+two_stage+"
                       "every_row"}));

  // The first: its components, its configuration (fixed keys, then each option's keys) and its
  // space (each option's parameters under /classes/car).
  const PipelineCandidate& c = accepted[0];
  EXPECT_FALSE(c.is_preset);
  EXPECT_EQ(c.components, (std::map<std::string, std::string>{{"preprocessing", "threshold"},
                                                              {"prediction", "cv"},
                                                              {"similarity", "center_distance_3d"},
                                                              {"association", "hungarian"},
                                                              {"life", "count"},
                                                              {"report", "every_row"}}));
  EXPECT_EQ(c.config,
            json::parse(R"({"name": "threshold+cv+center_distance_3d+hungarian+count+every_row",
      "classes": {"car": {"gate": true, "ego_motion": false,
        "preprocessing": [{"type": "score_threshold", "min_score": 0.2}],
        "prediction": {"type": "constant_velocity"},
        "similarity": {"type": "center_distance_3d", "threshold": 2},
        "association": {"type": "hungarian"},
        "life": {"type": "count", "min_hits": 3, "max_age": 3}}}})"));
  ASSERT_EQ(c.space.size(), 3u);
  EXPECT_EQ(c.space.parameters()[0].path, "/classes/car/preprocessing/0/min_score");
  EXPECT_EQ(c.space.parameters()[1].path, "/classes/car/similarity/threshold");
  EXPECT_EQ(c.space.parameters()[2].path, "/classes/car/life/min_hits");
  EXPECT_EQ(c.space.parameters()[2].type, ParameterType::Integer);
  EXPECT_EQ(c.space.read(c.config), (std::vector<double>{0.2, 2, 3}));
  // A parameter without a name is named by its option and path.
  ASSERT_EQ(accepted[1].space.size(), 3u);
  EXPECT_EQ(accepted[1].space.parameters()[1].name, "mahalanobis/similarity/threshold");
  // nms_secondary and two_stage bring no parameter: only the similarity's.
  EXPECT_EQ(accepted[4].space.size(), 1u);
  EXPECT_TRUE(accepted[4].config["classes"]["car"].contains("secondary_association"));

  // Another class: the same combinations, its own paths.
  const auto pedestrian = s.combinations("pedestrian", nullptr);
  ASSERT_EQ(pedestrian.size(), 6u);
  EXPECT_EQ(pedestrian[0].space.parameters()[1].path, "/classes/pedestrian/similarity/threshold");
  EXPECT_TRUE(pedestrian[0].config["classes"].contains("pedestrian"));
}

TEST(PipelineSpaceCombinations, ARequirementRejectsBeforeTheFactory) {
  // With "mahalanobis requires prediction cv" each combination is rejected by the first
  // failing requirement in stage order (preprocessing, ..., similarity, ..., life): the 4
  // nms_secondary + count ones by nms_secondary's, whatever their similarity; of the 4
  // zero_velocity + mahalanobis ones the other 3 by mahalanobis's (before two_stage's or the
  // factory); threshold + two_stage keeps its other 3.
  const PipelineSpace s = PipelineSpace::parse(small_catalogue(true), kName);
  std::vector<RejectedCombination> rejected;
  EXPECT_EQ(s.combinations("car", &rejected).size(), 6u);
  ASSERT_EQ(rejected.size(), 10u);
  EXPECT_EQ(count_reason(rejected, "similarity mahalanobis needs prediction cv"), 3u);
  EXPECT_EQ(count_reason(rejected, "life two_stage needs preprocessing nms_secondary"), 3u);
  EXPECT_EQ(count_reason(rejected, "preprocessing nms_secondary needs life two_stage"), 4u);
  EXPECT_EQ(count_reason(rejected, "Kalman"), 0u);
  for (const auto& r : rejected) {
    if (r.reason == "similarity mahalanobis needs prediction cv") {
      EXPECT_NE(r.name.find("+zero_velocity+mahalanobis+"), std::string::npos) << r.name;
    }
  }
}

TEST(PipelineSpaceCombinations, TheEmbeddedCataloguesCountAsByHand) {
  // kitti-pointrcnn: 3 x 3 x 8 x 3 x 4 x 3 = 2592. Preprocessing/life pairs that meet the
  // requirements: threshold or nms with count, confidence or track_score (6), nms_secondary with
  // two_stage (1). Prediction/similarity pairs for any life: 4 overlap/distance similarities x 3
  // predictions + mahalanobis and a_ll with cv or ca (2 + 2) + velocity_distance with
  // zero_velocity (1) = 17; confidence_distance (3 predictions) only with the confidence life
  // (2 pairs). Accepted: (7 x 17 + 2 x 3) x 3 associations x 3 reports = 1125.
  std::vector<RejectedCombination> rejected;
  EXPECT_EQ(PipelineSpace::embedded("kitti-pointrcnn").combinations("car", &rejected).size(),
            1125u);
  EXPECT_EQ(rejected.size(), 2592u - 1125);
  // vod-smurf adds center_distance_bev, the finite_difference prediction (which also serves
  // velocity_distance) and cv_doppler (a Kalman filter for mahalanobis and a_ll too):
  // 3 x 5 x 9 x 3 x 4 x 3 = 4860; per life 5 x 5 + 3 + 3 + 2 = 33 pairs, confidence_distance 5:
  // (7 x 33 + 2 x 5) x 9 = 2169.
  rejected.clear();
  EXPECT_EQ(PipelineSpace::embedded("vod-smurf").combinations("pedestrian", &rejected).size(),
            2169u);
  EXPECT_EQ(rejected.size(), 4860u - 2169);
  test::expect_named_error([] { (void)PipelineSpace::embedded("nuscenes"); }, "", "", "params",
                           "no pipeline space for parameter set 'nuscenes'");
}

}  // namespace
}  // namespace motbench
