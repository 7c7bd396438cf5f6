// The sequence viewer: its verdicts are the evaluator's CLEAR counts, object by object, and its
// page carries every drawn object of the data, the same bytes each time.
#include "results/sequence_view.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/eval/evaluation.hpp"
#include "core/io/input_error.hpp"
#include "support/paths.hpp"
#include "support/temp_folder.hpp"
#include "tests/results/sequence_view_case.hpp"

namespace motbench {
namespace {

namespace fs = std::filesystem;

struct Tally {
  double tp = 0, fn = 0, fp = 0, idsw = 0;
};

// The verdicts counted per evaluated class (objects of other classes must be Ignored).
std::vector<Tally> tally(const SequenceView& view, const std::vector<FrameVerdicts>& verdicts,
                         const EvalSettings& settings) {
  std::vector<Tally> out(settings.classes.size());
  auto slot = [&](Category c) -> Tally* {
    for (std::size_t k = 0; k < settings.classes.size(); ++k)
      if (settings.classes[k] == c) return &out[k];
    return nullptr;
  };
  for (std::size_t t = 0; t < verdicts.size(); ++t) {
    for (std::size_t i = 0; i < verdicts[t].gt.size(); ++i) {
      const Verdict v = verdicts[t].gt[i];
      Tally* s = slot(view.ground_truth[t][i].category);
      if (!s) {
        EXPECT_EQ(v, Verdict::Ignored);
        continue;
      }
      s->tp += v == Verdict::TruePositive || v == Verdict::IdSwitch;
      s->idsw += v == Verdict::IdSwitch;
      s->fn += v == Verdict::Missed;
      EXPECT_EQ(v == Verdict::Missed || v == Verdict::Ignored, verdicts[t].gt_matched_track[i] < 0);
    }
    for (std::size_t j = 0; j < verdicts[t].tracks.size(); ++j)
      if (Tally* s = slot(view.tracks[t][j].category))
        s->fp += verdicts[t].tracks[j] == Verdict::FalsePositive;
  }
  return out;
}

// Returns the CLEAR totals over classes, having checked each class against the evaluator.
Tally expect_clear_counts(const test::ViewCase& c, std::size_t k) {
  const SequenceView view = test::tracker_view(c, k);
  const std::vector<FrameVerdicts> verdicts = clear_verdicts(view, c.page.settings);
  EXPECT_EQ(verdicts.size(), view.num_frames());
  const SequenceMetrics metrics = evaluate_sequence(view, c.page.settings);
  const std::vector<Tally> counted = tally(view, verdicts, c.page.settings);
  Tally total;
  for (std::size_t cls = 0; cls < counted.size(); ++cls) {
    const Clear& clear = metrics.classes[cls].clear;
    SCOPED_TRACE(std::string(category_name(c.page.settings.classes[cls])));
    EXPECT_EQ(counted[cls].tp, clear.tp);
    EXPECT_EQ(counted[cls].fn, clear.fn);
    EXPECT_EQ(counted[cls].fp, clear.fp);
    EXPECT_EQ(counted[cls].idsw, clear.idsw);
    total.tp += clear.tp, total.fn += clear.fn, total.fp += clear.fp, total.idsw += clear.idsw;
  }
  return total;
}

TEST(SequenceView, VerdictsAreTheEvaluatorsClearCountsOnSynthetic) {
  const test::ViewCase c = test::view_case(
      "synthetic", "", "radar", "0008", {{"ab3dmot-mh", "vod-smurf"}, {"castrack", "vod-smurf"}});
  for (std::size_t k = 0; k < 2; ++k) {
    const Tally t = expect_clear_counts(c, k);
    // A scene with every kind of verdict, or the test would prove little.
    EXPECT_GT(t.tp, 100);
    EXPECT_GT(t.fn, 100);
    EXPECT_GT(t.fp, 0);
    EXPECT_GT(t.idsw, 0);
  }
}

TEST(SequenceView, VerdictsAreTheEvaluatorsClearCountsOnKitti) {
  MOTBENCH_REQUIRE_DIR(test::data_dir() + "/kitti");
  const test::ViewCase c = test::view_case("kitti", test::data_dir(), "pointrcnn", "0001",
                                           {{"ab3dmot", "kitti-pointrcnn"}});
  const Tally t = expect_clear_counts(c, 0);
  EXPECT_GT(t.idsw, 0);
  EXPECT_GT(t.fp, 0);
}

// The page's embedded data.
nlohmann::json page_json(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"data\">";
  const std::size_t a = html.find(open) + open.size(), b = html.find("</script>", a);
  return nlohmann::json::parse(html.substr(a, b - a));
}

TEST(SequenceView, PageHoldsEveryDrawnObjectAndIsDeterministic) {
  test::ViewCase c = test::view_case("synthetic", "", "lidar", "0009", {{"ab3dmot", ""}});
  c.page.settings.classes = {Category::Car, Category::Pedestrian};
  const std::string html = sequence_view_html(c.page);
  EXPECT_EQ(html, sequence_view_html(c.page));
  // Self-contained: nothing loaded from anywhere.
  EXPECT_EQ(html.find(" src="), std::string::npos);
  EXPECT_EQ(html.find(" href="), std::string::npos);
  const nlohmann::json data = page_json(html);
  const Sequence& seq = *c.sequence;
  ASSERT_EQ(data["frames"].size(), seq.num_frames());
  EXPECT_EQ(data["classes"], nlohmann::json({"car", "pedestrian"}));
  std::size_t cyclists = 0;
  for (std::size_t t = 0; t < seq.num_frames(); ++t) {
    const nlohmann::json& f = data["frames"][t];
    std::size_t gt = 0, dets = 0, tracks = 0;
    for (const auto& g : seq.ground_truth[t]) gt += g.category != Category::DontCare;
    for (const auto& d : seq.detections.at("lidar")[t])
      dets += d.category == Category::Car || d.category == Category::Pedestrian;
    for (const auto& o : c.page.trackers[0].tracks[t]) {
      tracks += o.category == Category::Car || o.category == Category::Pedestrian;
      cyclists += o.category == Category::Cyclist;
    }
    ASSERT_EQ(f["g"].size(), 7 * gt) << "frame " << t;
    ASSERT_EQ(f["d"].size(), 7 * dets) << "frame " << t;
    ASSERT_EQ(f["k"][0]["t"].size(), 8 * tracks) << "frame " << t;
    ASSERT_EQ(f["k"][0]["v"].size(), gt);
    // Centimetres: the first ground-truth box's centre.
    if (gt > 0 && seq.ground_truth[t][0].category != Category::DontCare) {
      EXPECT_EQ(f["g"][0].get<long>(), std::lround(seq.ground_truth[t][0].box.x * 100));
    }
  }
  EXPECT_GT(cyclists, 0u);  // the class filter left some out
}

TEST(SequenceView, ReadsViewOfDelftRadarPoints) {
  const std::string path = test::data_dir() + "/vod/radar/0008.json";
  if (!fs::exists(path)) {
    GTEST_SKIP() << "skipped: " << path << " is absent";
  }
  const PerFrame<RadarPoint> points = read_radar_points(path, 35);
  ASSERT_EQ(points.size(), 35u);
  std::size_t total = 0;
  for (const auto& f : points) total += f.size();
  EXPECT_GT(total, 35u * 50);
  // The file's first point of the first frame.
  EXPECT_NEAR(points[0][0].x, 1.8159040212631226, 1e-12);
  EXPECT_NEAR(points[0][0].radial_velocity, 0.011866635642945766, 1e-12);
  EXPECT_THROW(read_radar_points(path, 34), InputError);
}

TEST(SequenceView, BadRadarFileNamesFileAndField) {
  const test::TempFolder dir("bad_radar");
  const fs::path path =
      dir.write("radar.json", R"({"ordered_frame_info": ["1"], "radar_point_cloud_info":
      {"1": {"position": [[1, 2]], "velocity_r_compensated": [0.5]}}})");
  try {
    read_radar_points(path.string(), 1);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path.string()), std::string::npos) << what;
    EXPECT_NE(what.find("/radar_point_cloud_info/1/position/0"), std::string::npos) << what;
  }
  fs::remove(path);
}

}  // namespace
}  // namespace motbench
