// The report rule (`"report": {"min_score", "score": "detection" | "track_mean"}`) and AB3DMOT's
// offline track filter (`"offline_filter": {"min_mean_score"}`) on hand-made scenes, with the
// expected rows worked out by hand: the rule writes a row only when the last main-matched
// detection's score (score "detection"; a coasted row carries the last one) or the running mean
// of the track's main-matched detection scores, birth included (score "track_mean"), reaches the
// threshold, and changes no track; the offline filter drops every row of a track whose reported
// rows score below min_mean_score on average, class by class; without either block every preset
// writes the same bytes as before; a bad value is an InputError naming its JSON path.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/data/tracking_results_file.hpp"
#include "core/datasets/dataset_catalogue.hpp"
#include "core/geometry/image_projection.hpp"
#include "core/io/input_error.hpp"
#include "support/paths.hpp"
#include "trackers/kitti_reference_run.hpp"
#include "trackers/scene_stepper.hpp"

namespace motbench {
namespace {

using nlohmann::json;
using test::SceneStepper;
using test::tracker_with;

Detection car(double x, double y, double score) {
  Detection d;
  d.category = Category::Car;
  d.box = Box{x, y, 0.8, 4.0, 1.8, 1.6, 0.0};
  d.score = score;
  return d;
}

Detection pedestrian(double x, double y, double score) {
  Detection d;
  d.category = Category::Pedestrian;
  d.box = Box{x, y, 0.9, 0.8, 0.7, 1.8, 0.0};
  d.score = score;
  return d;
}

// AB3DMOT with min_hits 1 (every track reported from its birth; max_age 2: one missed frame is
// reported as the prediction) and `extra` merged into the pipeline.
json ab3dmot_min_hits_1(const json& extra = json::object()) {
  json pipeline = {{"life", {{"min_hits", 1}}}};
  pipeline.update(extra);
  return {{"pipeline", pipeline}};
}

bool same_row(const TrackedObject& a, const TrackedObject& b) {
  return a.track_id == b.track_id && a.category == b.category && a.box.x == b.box.x &&
         a.box.y == b.box.y && a.box.z == b.box.z && a.box.l == b.box.l && a.box.w == b.box.w &&
         a.box.h == b.box.h && a.box.yaw == b.box.yaw && a.score == b.score && a.alpha == b.alpha &&
         a.image_box.has_value() == b.image_box.has_value();
}

// The tracks of both trackers are the same, field by field (the rule changes no track).
void expect_same_tracks(std::span<const Track> a, std::span<const Track> b, const std::string& at) {
  ASSERT_EQ(a.size(), b.size()) << at;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Track &x = a[i], &y = b[i];
    EXPECT_TRUE(x.id == y.id && x.box.x == y.box.x && x.box.y == y.box.y && x.box.z == y.box.z &&
                x.box.l == y.box.l && x.box.w == y.box.w && x.box.h == y.box.h &&
                x.box.yaw == y.box.yaw && x.x == y.x && x.P == y.P && x.hits == y.hits &&
                x.time_since_update == y.time_since_update && x.matched == y.matched &&
                x.life_state == y.life_state && x.life_score == y.life_score &&
                x.confidence == y.confidence && x.score_sum == y.score_sum &&
                x.scored_hits == y.scored_hits)
        << at << ": track " << i << " (id " << x.id << " / " << y.id << ") differs";
  }
}

std::vector<int> ids_of(const std::vector<TrackedObject>& rows) {
  std::vector<int> ids;
  for (const TrackedObject& o : rows) ids.push_back(o.track_id);
  return ids;
}

// Steps a tracker without and one with a report rule through the same frames; checks after
// each frame that the tracks are the same and that the rule's rows are the plain rows it keeps
// (same order, same values); returns the ids reported with the rule, frame by frame.
std::vector<std::vector<int>> step_both(const std::string& preset, const json& plain_layer,
                                        const json& rule_layer,
                                        const std::vector<std::vector<Detection>>& frames,
                                        std::vector<std::vector<TrackedObject>>* plain_rows) {
  SceneStepper plain(tracker_with(preset, plain_layer)), rule(tracker_with(preset, rule_layer));
  std::vector<std::vector<int>> ids;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const auto a = plain.step(frames[f]);
    const auto b = rule.step(frames[f]);
    expect_same_tracks(plain.tracks(Category::Car), rule.tracks(Category::Car),
                       "frame " + std::to_string(f));
    std::size_t k = 0;
    for (const TrackedObject& o : b) {
      while (k < a.size() && a[k].track_id != o.track_id) ++k;
      EXPECT_TRUE(k < a.size() && same_row(a[k], o))
          << "frame " << f << ": row of track " << o.track_id << " is not a plain row";
    }
    ids.push_back(ids_of(b));
    if (plain_rows) plain_rows->push_back(a);
  }
  return ids;
}

// Car A at x = 10 and car B at x = 30, 5 m to the side; a negative score means "not detected".
std::vector<std::vector<Detection>> two_cars(const std::vector<double>& a,
                                             const std::vector<double>& b) {
  std::vector<std::vector<Detection>> frames(std::max(a.size(), b.size()));
  for (std::size_t f = 0; f < frames.size(); ++f) {
    if (f < a.size() && a[f] >= 0) frames[f].push_back(car(10, 0, a[f]));
    if (f < b.size() && b[f] >= 0) frames[f].push_back(car(30, 5, b[f]));
  }
  return frames;
}

constexpr double kMiss = -1;

// (a) score "detection": threshold 3, A (id 1) 5 1 2 - 3 1, B (id 2) 1 6 - 6 2 6. Rows:
//   frame 0: A 5 yes, B 1 no;  1: A 1 no, B 6 yes;  2: A 2 no, B coasted (last 6) yes;
//   3: A coasted (last 2) no, B 6 yes;  4: A 3 yes (>=), B 2 no;  5: A 1 no, B 6 yes.
TEST(ReportRule, DetectionScoreWritesOnlyRowsWhoseDetectionReachesTheThreshold) {
  const auto frames = two_cars({5, 1, 2, kMiss, 3, 1}, {1, 6, kMiss, 6, 2, 6});
  std::vector<std::vector<TrackedObject>> plain;
  const auto ids = step_both(
      "ab3dmot", ab3dmot_min_hits_1(),
      ab3dmot_min_hits_1({{"report", {{"min_score", 3}, {"score", "detection"}}}}), frames, &plain);
  const std::vector<std::vector<int>> expected = {{1}, {2}, {2}, {2}, {1}, {2}};
  EXPECT_EQ(ids, expected);
  // Without the rule every track is reported each frame, a coasted one with its last
  // detection's score and its prediction's box.
  for (const auto& rows : plain) EXPECT_EQ(rows.size(), 2u);
  ASSERT_EQ(plain[2].size(), 2u);
  EXPECT_EQ(plain[2][1].track_id, 2);
  EXPECT_EQ(plain[2][1].score, 6);
  EXPECT_EQ(plain[3][0].track_id, 1);
  EXPECT_EQ(plain[3][0].score, 2);
}

TEST(ReportRule, DetectionIsTheDefaultScoreAndTheRuleMayBeSetPerClass) {
  const auto frames = two_cars({5, 1, 2, kMiss, 3, 1}, {1, 6, kMiss, 6, 2, 6});
  const auto ids = step_both("ab3dmot", ab3dmot_min_hits_1(),
                             ab3dmot_min_hits_1({{"report", {{"min_score", 3}}}}), frames, nullptr);
  const std::vector<std::vector<int>> expected = {{1}, {2}, {2}, {2}, {1}, {2}};
  EXPECT_EQ(ids, expected);
  // A pedestrian rule leaves the cars alone.
  json layer = ab3dmot_min_hits_1();
  layer["classes"]["pedestrian"]["report"] = {{"min_score", 100}};
  const auto cars = step_both("ab3dmot", ab3dmot_min_hits_1(), layer, frames, nullptr);
  for (const auto& f : cars) EXPECT_EQ(f.size(), 2u);
}

// (b) score "track_mean": threshold 3. A (id 1) 5 1 1 5 - 0.5: means 5, 3, 2.33, 3, 3 (the
// coasted frame adds nothing), 2.5 -> reported in frames 0, 1, 3, 4. B (id 2) 2 4 6 6 6 6:
// means 2, 3, 4, 4.5, 4.8, 5 -> frames 1 to 5. (With score "detection", A would be reported in
// frames 0, 3 and 4 (coasted, last 5), B in frames 1 to 5.)
TEST(ReportRule, TrackMeanIsTheRunningMeanOfTheMatchedDetectionScoresBirthIncluded) {
  const auto frames = two_cars({5, 1, 1, 5, kMiss, 0.5}, {2, 4, 6, 6, 6, 6});
  const auto ids =
      step_both("ab3dmot", ab3dmot_min_hits_1(),
                ab3dmot_min_hits_1({{"report", {{"min_score", 3}, {"score", "track_mean"}}}}),
                frames, nullptr);
  const std::vector<std::vector<int>> expected = {{1}, {1, 2}, {2}, {1, 2}, {1, 2}, {2}};
  EXPECT_EQ(ids, expected);
  const auto by_detection =
      step_both("ab3dmot", ab3dmot_min_hits_1(),
                ab3dmot_min_hits_1({{"report", {{"min_score", 3}}}}), frames, nullptr);
  const std::vector<std::vector<int>> expected_by_detection = {{1}, {2}, {2}, {1, 2}, {1, 2}, {2}};
  EXPECT_EQ(by_detection, expected_by_detection);
}

// SimpleTrack: a detection matched only in the second stage keeps the track alive but is not
// one of its matched detections. Scores 0.8 (birth) 0.8, then 0.2 (second stage), then 0.78:
// mean over the main matches (0.8 + 0.8 + 0.78) / 3 = 0.7933 >= 0.79, reported in frame 3; with
// the 0.2 counted it would be 0.645. Score "detection" at 0.79 drops frame 3 (0.78).
TEST(ReportRule, TrackMeanCountsOnlyTheMainAssociation) {
  const std::vector<std::vector<Detection>> frames = {
      {car(10, 2, 0.8)}, {car(10, 2, 0.8)}, {car(10, 2, 0.2)}, {car(10, 2, 0.78)}};
  const json mean = {{"pipeline", {{"report", {{"min_score", 0.79}, {"score", "track_mean"}}}}}};
  std::vector<std::vector<TrackedObject>> plain;
  const auto ids = step_both("simpletrack", json::object(), mean, frames, &plain);
  // Without the rule: reported when matched in the main association (frames 0, 1, 3).
  EXPECT_EQ(plain[0].size(), 1u);
  EXPECT_EQ(plain[1].size(), 1u);
  EXPECT_TRUE(plain[2].empty());
  ASSERT_EQ(plain[3].size(), 1u);
  const std::vector<std::vector<int>> expected = {{1}, {1}, {}, {1}};
  EXPECT_EQ(ids, expected);
  const json detection = {{"pipeline", {{"report", {{"min_score", 0.79}}}}}};
  const auto by_detection = step_both("simpletrack", json::object(), detection, frames, nullptr);
  const std::vector<std::vector<int>> expected_by_detection = {{1}, {1}, {}, {}};
  EXPECT_EQ(by_detection, expected_by_detection);
}

// SimpleTrack reports an unmatched tentative track with its score x 0.01 in the row; the rule
// still looks at the last matched detection's score (0.9 here, row score 0.009).
TEST(ReportRule, ACoastedTentativeSimpleTrackRowIsJudgedByItsLastDetection) {
  // Frames 0-2 (early frames: confirmed at birth) hold a car far away so that frame 3 is past
  // the early frames; the car of interest is born in frame 3 (tentative) and missed in frame 4.
  const std::vector<std::vector<Detection>> frames = {{car(50, 20, 0.9)},
                                                      {car(50, 20, 0.9)},
                                                      {car(50, 20, 0.9)},
                                                      {car(50, 20, 0.9), car(10, 2, 0.9)},
                                                      {car(50, 20, 0.9)}};
  const json rule = {{"pipeline", {{"report", {{"min_score", 0.5}}}}}};
  std::vector<std::vector<TrackedObject>> plain;
  const auto ids = step_both("simpletrack", json::object(), rule, frames, &plain);
  ASSERT_EQ(plain[4].size(), 2u);
  EXPECT_EQ(plain[4][1].track_id, 2);
  EXPECT_NEAR(plain[4][1].score, 0.009, 1e-12);
  const std::vector<std::vector<int>> expected = {{1}, {1}, {1}, {1, 2}, {1, 2}};
  EXPECT_EQ(ids, expected);
}

// Every preset, with a parameter set in each score unit: on a scene of moving cars and
// pedestrians with misses, clutter and scores spread over the detector's range, the rule keeps
// exactly the plain rows whose track's last main-matched detection (score "detection") or whose
// running mean of main-matched detection scores (score "track_mean", accumulated here from the
// plain tracker's tracks frame by frame) reaches the threshold, and changes no track.
std::vector<std::vector<Detection>> busy_scene(double low, double high, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const auto uniform = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  struct Object {
    Detection d;
    double vx;
  };
  std::vector<Object> objects;
  for (int i = 0; i < 4; ++i) objects.push_back({car(-10.0 * i, 6.0 * i, 0), 0.5 + 0.15 * i});
  for (int i = 0; i < 3; ++i) objects.push_back({pedestrian(5.0 * i, 30 + 4.0 * i, 0), 0.1});
  std::vector<std::vector<Detection>> frames(40);
  for (auto& frame : frames) {
    for (Object& o : objects) {
      o.d.box.x += o.vx;
      if (uniform() < 0.2) continue;
      Detection d = o.d;
      d.box.x += (uniform() - 0.5) * 0.2;
      d.box.y += (uniform() - 0.5) * 0.2;
      d.score = low + (high - low) * uniform();
      frame.push_back(d);
    }
    Detection clutter = uniform() < 0.5 ? car(0, 0, 0) : pedestrian(0, 0, 0);
    clutter.box.x = 60 + uniform() * 40;
    clutter.box.y = -40 + uniform() * 80;
    clutter.score = low + (high - low) * uniform();
    frame.push_back(clutter);
  }
  return frames;
}

struct RuleCase {
  std::string preset, params;
  double low, high, threshold;  // the scene's score range and the report threshold
};

TEST(ReportRule, EveryPresetKeepsExactlyTheRowsThatPassAndTheSameTracks) {
  const std::vector<RuleCase> cases = {
      {"ab3dmot", "", 0.1, 1, 0.5},
      {"ab3dmot-mh", "", 0.1, 1, 0.5},
      {"ab3dmot-all", "", 0.1, 1, 0.5},
      {"centerpoint", "", 0.1, 1, 0.5},
      {"simpletrack", "", 0.1, 1, 0.8},
      {"castrack", "", -0.8, 10, 5},
      {"ab3dmot", "kitti-pointrcnn", -0.8, 10, 4},
      {"centerpoint", "kitti-pointrcnn", -0.8, 10, 4},
      {"simpletrack", "kitti-pointrcnn", -0.8, 10, 4},
      {"ab3dmot", "vod-smurf", 0.1, 1, 0.5},
      {"ab3dmot-all", "vod-smurf", 0.1, 1, 0.5},
      {"castrack", "vod-smurf", 0.1, 1, 0.6},
  };
  for (const RuleCase& c : cases)
    for (const char* score : {"detection", "track_mean"}) {
      const std::string what = c.preset + " " + c.params + " " + score;
      const auto frames = busy_scene(c.low, c.high, 20261217);
      const json rule = {
          {"pipeline", {{"report", {{"min_score", c.threshold}, {"score", score}}}}}};
      SceneStepper plain(tracker_with(c.preset, json::object(), c.params));
      SceneStepper with_rule(tracker_with(c.preset, rule, c.params));
      std::map<int, std::pair<double, int>> sums;  // id -> (sum, count) of main matches
      std::size_t kept = 0, dropped = 0;
      for (std::size_t f = 0; f < frames.size(); ++f) {
        const auto a = plain.step(frames[f]);
        const auto b = with_rule.step(frames[f]);
        std::map<int, const Track*> tracks;
        for (Category cat : {Category::Car, Category::Pedestrian}) {
          expect_same_tracks(plain.tracks(cat), with_rule.tracks(cat),
                             what + " frame " + std::to_string(f));
          for (const Track& t : plain.tracks(cat)) {
            tracks[t.id] = &t;
            if (t.matched) {
              sums[t.id].first += t.detection.score;
              ++sums[t.id].second;
            }
          }
        }
        std::vector<TrackedObject> expected;
        for (const TrackedObject& o : a) {
          ASSERT_TRUE(tracks.count(o.track_id)) << what << ": reported track " << o.track_id;
          const Track& t = *tracks[o.track_id];
          if (c.preset != "simpletrack") {
            EXPECT_EQ(o.score, t.detection.score) << what;
          }
          const auto& [sum, n] = sums[o.track_id];
          const double value = std::string(score) == "detection" ? t.detection.score : sum / n;
          if (value >= c.threshold)
            expected.push_back(o);
          else
            ++dropped;
        }
        kept += expected.size();
        ASSERT_EQ(b.size(), expected.size()) << what << " frame " << f;
        for (std::size_t i = 0; i < b.size(); ++i)
          EXPECT_TRUE(same_row(b[i], expected[i])) << what << " frame " << f << " row " << i;
      }
      EXPECT_GT(kept, 20u) << what;
      EXPECT_GT(dropped, 5u) << what;
    }
}

// (c) The offline filter, on whole sequences. AB3DMOT with min_hits 1, max_age 2, five frames:
//   car A (id 1) 4 4 1 -  : rows 4, 4, 1, 1 (coasted)  mean 2.5  (3.0 without the coasted row)
//   car B (id 2) 2 5 3 -  : rows 2, 5, 3, 3            mean 3.25
//   pedestrian C (id 3) 0.4 0.4 -  : rows 0.4, 0.4, 0.4  mean 0.4
//   pedestrian D (id 4) 0.6 0.4 0.6 - : rows 0.6, 0.4, 0.6, 0.6  mean 0.55
struct FilterScene {
  Sequence sequence;
  PerFrame<Detection> detections;
};

FilterScene filter_scene() {
  FilterScene s;
  s.sequence.name = "filter";
  for (int k = 0; k < 5; ++k) s.sequence.timestamps.push_back(0.1 * k);
  s.detections = {{car(10, 0, 4), car(30, 5, 2), pedestrian(10, 15, 0.4), pedestrian(20, 15, 0.6)},
                  {car(10, 0, 4), car(30, 5, 5), pedestrian(10, 15, 0.4), pedestrian(20, 15, 0.4)},
                  {car(10, 0, 1), car(30, 5, 3), pedestrian(20, 15, 0.6)},
                  {},
                  {}};
  return s;
}

// The ids of the rows, frame by frame; every row must be the plain run's row of its track.
std::vector<std::set<int>> filtered_ids(const json& layer, const PerFrame<TrackedObject>& plain,
                                        bool* offline = nullptr) {
  const FilterScene s = filter_scene();
  MultiClassTracker tracker = tracker_with("ab3dmot", layer);
  if (offline) *offline = tracker.offline();
  const auto out = tracker.run(s.sequence, s.detections);
  std::vector<std::set<int>> ids(out.size());
  for (std::size_t f = 0; f < out.size(); ++f)
    for (const TrackedObject& o : out[f]) {
      ids[f].insert(o.track_id);
      bool found = false;
      for (const TrackedObject& p : plain[f]) found = found || same_row(o, p);
      EXPECT_TRUE(found) << "frame " << f << " track " << o.track_id;
    }
  return ids;
}

TEST(OfflineFilter, DropsEveryRowOfATrackWhoseReportedRowsScoreBelowTheMeanPerClass) {
  const FilterScene s = filter_scene();
  MultiClassTracker plain_tracker = tracker_with("ab3dmot", ab3dmot_min_hits_1());
  EXPECT_FALSE(plain_tracker.offline());
  const auto plain = plain_tracker.run(s.sequence, s.detections);
  const std::vector<std::set<int>> all = {{1, 2, 3, 4}, {1, 2, 3, 4}, {1, 2, 3, 4}, {1, 2, 4}, {}};
  ASSERT_EQ(filtered_ids(ab3dmot_min_hits_1(), plain), all);
  // The hand-computed means need these row scores.
  ASSERT_EQ(plain[3].size(), 3u);
  EXPECT_EQ(plain[3][0].score, 1);    // A coasted
  EXPECT_EQ(plain[3][1].score, 3);    // B coasted
  EXPECT_EQ(plain[3][2].score, 0.6);  // D coasted

  // Cars at 3: A (2.5) goes, B (3.25) stays; the pedestrians have no filter.
  json cars = ab3dmot_min_hits_1();
  cars["classes"]["car"]["offline_filter"] = {{"min_mean_score", 3}};
  bool offline = false;
  const std::vector<std::set<int>> without_a = {{2, 3, 4}, {2, 3, 4}, {2, 3, 4}, {2, 4}, {}};
  EXPECT_EQ(filtered_ids(cars, plain, &offline), without_a);
  EXPECT_TRUE(offline);

  // And pedestrians at 0.5: C (0.4) goes, D (0.55) stays.
  json both = cars;
  both["classes"]["pedestrian"]["offline_filter"] = {{"min_mean_score", 0.5}};
  const std::vector<std::set<int>> without_a_c = {{2, 4}, {2, 4}, {2, 4}, {2, 4}, {}};
  EXPECT_EQ(filtered_ids(both, plain), without_a_c);

  // One threshold for every class (the pipeline): 3 removes both pedestrians.
  const json pipeline = ab3dmot_min_hits_1({{"offline_filter", {{"min_mean_score", 3}}}});
  const std::vector<std::set<int>> only_b = {{2}, {2}, {2}, {2}, {}};
  EXPECT_EQ(filtered_ids(pipeline, plain), only_b);

  // A mean equal to the threshold is kept: B's 3.25.
  json equal = ab3dmot_min_hits_1();
  equal["classes"]["car"]["offline_filter"] = {{"min_mean_score", 3.25}};
  EXPECT_EQ(filtered_ids(equal, plain), without_a);
}

TEST(OfflineFilter, AveragesTheRowsTheReportRuleWrote) {
  // With report.min_score 2 on cars, A writes only its rows of score 4 (frames 0, 1): mean 4,
  // kept by a filter at 3; B's rows are all >= 2: mean 3.25, kept.
  const FilterScene s = filter_scene();
  const auto plain = tracker_with("ab3dmot", ab3dmot_min_hits_1()).run(s.sequence, s.detections);
  json layer = ab3dmot_min_hits_1();
  layer["classes"]["car"]["report"] = {{"min_score", 2}};
  layer["classes"]["car"]["offline_filter"] = {{"min_mean_score", 3}};
  const std::vector<std::set<int>> expected = {{1, 2, 3, 4}, {1, 2, 3, 4}, {2, 3, 4}, {2, 4}, {}};
  EXPECT_EQ(filtered_ids(layer, plain), expected);
}

// (d) No behaviour change: without a report or offline_filter block, and with blocks that let
// everything through, every preset writes the same bytes.
std::vector<json> neutral_layers() {
  return {
      {{"pipeline", {{"report", json::object()}}}},
      {{"pipeline", {{"report", {{"min_score", -1e300}}}}}},
      {{"pipeline", {{"report", {{"min_score", -1e300}, {"score", "track_mean"}}}}}},
      {{"pipeline", {{"offline_filter", {{"min_mean_score", -1e300}}}}}},
  };
}

void expect_neutral_blocks_change_nothing(const std::string& preset, const std::string& params,
                                          const std::vector<Sequence>& sequences,
                                          const std::string& source, FileConvention convention) {
  MultiClassTracker original = tracker_with(preset, json::object(), params);
  std::vector<std::string> texts;
  for (const Sequence& s : sequences)
    texts.push_back(format_tracking_results(original.run(s, source), convention));
  for (const json& layer : neutral_layers()) {
    MultiClassTracker t = tracker_with(preset, layer, params);
    for (std::size_t i = 0; i < sequences.size(); ++i)
      EXPECT_EQ(format_tracking_results(t.run(sequences[i], source), convention), texts[i])
          << preset << " " << params << " " << layer.dump() << " on " << sequences[i].name;
  }
}

TEST(ReportRule, NeutralBlocksChangeNoByteOnADenseScene) {
  Sequence seq;
  seq.name = "busy";
  const auto frames = busy_scene(0.1, 1, 7);
  for (std::size_t k = 0; k < frames.size(); ++k) seq.timestamps.push_back(0.1 * k);
  seq.detections["busy"] = frames;
  for (const std::string params : {"", "vod-smurf"})
    for (const char* preset :
         {"ab3dmot", "ab3dmot-mh", "ab3dmot-all", "castrack", "simpletrack", "centerpoint"})
      expect_neutral_blocks_change_nothing(preset, params, {seq}, "busy",
                                           FileConvention::KittiCamera);
}

// The row counts of the reference runs (README), with kitti-pointrcnn on the ten KITTI training
// sequences: unchanged, and unchanged by neutral blocks.
TEST(ReportRule, KittiReferenceRunsWriteTheSameRowsAsBefore) {
  MOTBENCH_REQUIRE_DIR(test::data_dir() + "/kitti");
  const auto dataset = open_dataset("kitti", test::data_dir());
  std::vector<Sequence> sequences;
  for (const std::string& s : test::kitti_training_split())
    sequences.push_back(dataset->load(s, {"pointrcnn"}));
  struct Expected {
    const char* preset;
    std::size_t car, pedestrian, cyclist, total;
  };
  const Expected runs[] = {{"ab3dmot", 21967, 17344, 1607, 0},
                           {"simpletrack", 23281, 3049, 1237, 0},
                           {"centerpoint", 28022, 6648, 2467, 0},
                           {"castrack", 0, 0, 0, 18633}};
  for (const Expected& e : runs) {
    MultiClassTracker t = tracker_with(e.preset, json::object(), "kitti-pointrcnn");
    std::map<Category, std::size_t> rows;
    std::size_t total = 0;
    for (const Sequence& s : sequences)
      for (const auto& frame : t.run(s, "pointrcnn"))
        for (const TrackedObject& o : frame) {
          ++rows[o.category];
          ++total;
        }
    if (e.total) {
      EXPECT_EQ(total, e.total) << e.preset;
    } else {
      EXPECT_EQ(rows[Category::Car], e.car) << e.preset;
      EXPECT_EQ(rows[Category::Pedestrian], e.pedestrian) << e.preset;
      EXPECT_EQ(rows[Category::Cyclist], e.cyclist) << e.preset;
    }
    expect_neutral_blocks_change_nothing(e.preset, "kitti-pointrcnn", sequences, "pointrcnn",
                                         dataset->convention());
  }
}

// (e) Bad values are InputErrors naming the JSON path and the layer.
// "image_box": a car driving 1 m per frame, detected in frames 0 and 1 (each detection's image
// box a marker of its frame), missed in frame 2, where AB3DMOT (max_age 2) reports the
// prediction. "detection" keeps the frame-1 marker on the coasted row; "projected" writes the
// projection of every row's own 3D box by the sequence's P2; "projected_when_missed" only that
// of the coasted row. Every other field of the rows is the same in the three modes.
std::vector<TrackedObject> image_box_rows(const std::string& mode,
                                          const CameraCalibration& camera) {
  SceneStepper stepper(
      tracker_with("ab3dmot", ab3dmot_min_hits_1({{"report", {{"image_box", mode}}}})), camera);
  std::vector<TrackedObject> out;  // the car's row, frame by frame
  for (int f = 0; f < 3; ++f) {
    std::vector<Detection> frame;
    if (f < 2) {
      frame.push_back(car(10 + f, 0, 5));
      frame.back().image_box = ImageBox{double(f), 1, 100, 101};
    }
    const auto rows = stepper.step(frame);
    EXPECT_EQ(rows.size(), 1u) << mode << " frame " << f;
    if (!rows.empty()) out.push_back(rows[0]);
  }
  return out;
}

CameraCalibration pinhole_camera() {
  CameraCalibration c;
  c.p2 << 700, 0, 600, 0, 0, 700, 180, 0, 0, 0, 1, 0;
  return c;
}

void expect_image_box(const TrackedObject& row, const ImageBox& expected, const std::string& at) {
  ASSERT_TRUE(row.image_box.has_value()) << at;
  EXPECT_EQ(row.image_box->x1, expected.x1) << at;
  EXPECT_EQ(row.image_box->y1, expected.y1) << at;
  EXPECT_EQ(row.image_box->x2, expected.x2) << at;
  EXPECT_EQ(row.image_box->y2, expected.y2) << at;
}

TEST(ReportImageBox, DetectionProjectedOrProjectedOnlyWhenMissed) {
  const CameraCalibration camera = pinhole_camera();
  const auto projection = [&](const TrackedObject& row) {
    return project_to_image(camera.p2, to_kitti_camera(row.box));
  };
  const auto detection = image_box_rows("detection", camera);
  const auto projected = image_box_rows("projected", camera);
  const auto when_missed = image_box_rows("projected_when_missed", camera);
  ASSERT_EQ(detection.size(), 3u);
  ASSERT_EQ(projected.size(), 3u);
  ASSERT_EQ(when_missed.size(), 3u);
  for (int f = 0; f < 3; ++f) {
    const std::string at = "frame " + std::to_string(f);
    const ImageBox marker{double(std::min(f, 1)), 1, 100, 101};  // frame 2: frame 1's, stale
    expect_image_box(detection[f], marker, "detection " + at);
    expect_image_box(projected[f], projection(projected[f]), "projected " + at);
    expect_image_box(when_missed[f], f < 2 ? marker : projection(when_missed[f]),
                     "projected_when_missed " + at);
    EXPECT_TRUE(same_row(detection[f], projected[f])) << at;
    EXPECT_TRUE(same_row(detection[f], when_missed[f])) << at;
  }
  // The car is straight ahead, so its projection straddles the principal column u = 600.
  EXPECT_LT(projected[2].image_box->x1, 600);
  EXPECT_GT(projected[2].image_box->x2, 600);
}

TEST(ReportImageBox, AProjectionNeedsTheSequencesCalibration) {
  SceneStepper stepper(
      tracker_with("ab3dmot", ab3dmot_min_hits_1({{"report", {{"image_box", "projected"}}}})));
  try {
    stepper.step({car(10, 0, 5)});
    ADD_FAILURE() << "projected without a calibration";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("calibration"), std::string::npos) << e.what();
  }
}

TEST(ReportRule, BadValuesAreInputErrorsNamingTheJsonPath) {
  struct Bad {
    json layer;
    std::string path;
  };
  const std::vector<Bad> cases = {
      {{{"pipeline", {{"report", {{"min_score", 1}, {"score", "mean"}}}}}},
       "/classes/car/report/score"},
      {{{"pipeline", {{"report", {{"min_scor", 1}}}}}}, "/classes/car/report/min_scor"},
      {{{"pipeline", {{"report", {{"min_score", "high"}}}}}}, "/classes/car/report/min_score"},
      {{{"classes", {{"pedestrian", {{"report", {{"score", "mean"}}}}}}}},
       "/classes/pedestrian/report/score"},
      {{{"pipeline", {{"report", 3}}}}, "/classes/car/report"},
      {{{"pipeline", {{"offline_filter", json::object()}}}},
       "/classes/car/offline_filter/min_mean_score"},
      {{{"pipeline", {{"offline_filter", {{"min_mean_score", 1}, {"threshold", 2}}}}}},
       "/classes/car/offline_filter/threshold"},
      {{{"pipeline", {{"report", {{"image_box", "smoothed"}}}}}}, "/classes/car/report/image_box"},
      {{{"pipeline", {{"frame", "kitti_lidar"}, {"report", {{"image_box", "projected"}}}}}},
       "/classes/car/report/image_box"},
  };
  for (const Bad& c : cases) {
    try {
      tracker_with("ab3dmot", c.layer);
      ADD_FAILURE() << "accepted " << c.layer.dump();
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(c.path), std::string::npos) << what << " (expected " << c.path << ")";
      EXPECT_NE(what.find("test"), std::string::npos) << what;  // the layer
    }
  }
}

}  // namespace
}  // namespace motbench
