// The sparse evaluator (similarities only for pairs that can overlap, matchings per group of
// connected cells) against the dense one it replaced (dense_oracle.hpp): on every reference case
// of ../shared/reference/eval, with every similarity, and on random dense scenes (clusters of
// overlapping boxes, duplicated boxes for exact ties, distractors and DontCare regions), the
// same kept ids, the same similarity in every cell bit for bit, and every HOTA / CLEAR /
// Identity field equal to 1e-12.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/eval/dense_oracle.hpp"
#include "core/eval/results_json.hpp"
#include "core/eval/tracking_file_evaluation.hpp"
#include "support/expect_json_near.hpp"
#include "support/paths.hpp"

namespace motbench {
namespace {

namespace fs = std::filesystem;

// Compares one class of one sequence; returns the number of stored (nonzero) cells.
std::size_t expect_same_as_dense(const SequenceView& seq, Category cls, const EvalSettings& s,
                                 const std::string& label) {
  const ClassSequenceData sparse = preprocess(seq, cls, s);
  const dense_oracle::DenseSequenceData dense = dense_oracle::preprocess(seq, cls, s);
  EXPECT_EQ(sparse.gt_ids, dense.gt_ids) << label;
  EXPECT_EQ(sparse.tracker_ids, dense.tracker_ids) << label;
  EXPECT_EQ(sparse.num_gt_ids, dense.num_gt_ids) << label;
  EXPECT_EQ(sparse.num_tracker_ids, dense.num_tracker_ids) << label;
  std::size_t cells = 0;
  for (std::size_t t = 0; t < dense.num_frames(); ++t) {
    const ScoreMatrix got = sparse.similarity[t].to_dense();
    EXPECT_TRUE(got.rows() == dense.similarity[t].rows() &&
                got.cols() == dense.similarity[t].cols() && got == dense.similarity[t])
        << label << " frame " << t;
    cells += sparse.similarity[t].entries().size();
  }
  const Count count = evaluate_count(sparse);
  const ClassMetrics expected{dense_oracle::evaluate_hota(dense),
                              dense_oracle::evaluate_clear(dense),
                              dense_oracle::evaluate_identity(dense), count, {}};
  const ClassMetrics actual{evaluate_hota(sparse), evaluate_clear(sparse),
                            evaluate_identity(sparse), count, {}};
  int compared = 0;
  test::expect_json_near(nlohmann::json(class_metrics_to_json(expected)),
                         class_metrics_to_json(actual), 1e-12, label, compared);
  EXPECT_GT(compared, 200) << label;
  return cells;
}

TEST(DenseEquivalence, EveryReferenceCaseWithEverySimilarity) {
  const fs::path root = fs::path(test::reference_dir()) / "eval";
  MOTBENCH_REQUIRE_DIR(root.string());
  int cases = 0;
  std::size_t cells = 0;
  for (const auto& d : fs::directory_iterator(root)) {
    if (!d.is_directory()) continue;
    const std::string name = d.path().filename().string();
    const bool vod = name.rfind("vod", 0) == 0;
    const Protocol protocol = vod ? vod_protocol() : kitti_protocol();
    std::vector<std::string> warnings;
    const std::string dir = d.path().string();
    const std::vector<LoadedSequence> sequences = load_sequences(
        EvalInputs{dir + "/gt", dir + "/tracker", dir + "/seqmap"}, protocol, warnings);
    for (SimilarityKind kind : {SimilarityKind::ImageIou, SimilarityKind::BevIou,
                                SimilarityKind::Iou3d, SimilarityKind::CenterDistance}) {
      if (vod && kind == SimilarityKind::ImageIou) continue;  // VoD has no image boxes
      for (double min_height : {25.0, -1.0}) {
        EvalSettings s = read_as_copies(default_settings(protocol));
        s.similarity.kind = kind;
        s.min_height = min_height;
        for (const LoadedSequence& seq : sequences)
          for (Category cls : s.classes)
            cells += expect_same_as_dense(seq.view(), cls, s,
                                          name + " " + std::string(similarity_name(kind)) + " " +
                                              seq.name + " " + std::string(category_name(cls)));
        ++cases;
      }
    }
  }
  EXPECT_EQ(cases, 3 * 8 + 2 * 6);
  EXPECT_GT(cells, 10000u);
}

// A dense scene: objects in a few clusters (many overlapping pairs), some tracker boxes exact
// copies of ground truth or of each other (ties), track ids switching now and then, distractor
// classes and DontCare regions for the KITTI rules, image boxes projected from x and y.
struct RandomScene {
  PerFrame<GroundTruthObject> gt;
  PerFrame<TrackedObject> tracks;
};

ImageBox image_of(const Box& b) {
  return ImageBox{100 + 20 * b.y, 50 + 5 * b.x, 100 + 20 * (b.y + b.w), 50 + 5 * (b.x + b.l)};
}

RandomScene random_scene(std::mt19937& rng, int frames, int objects) {
  std::uniform_real_distribution<double> u(0, 1);
  RandomScene s;
  s.gt.resize(frames), s.tracks.resize(frames);
  const Category categories[] = {Category::Car,     Category::Car, Category::Pedestrian,
                                 Category::Cyclist, Category::Van, Category::PersonSitting};
  std::vector<Box> at(objects);
  for (Box& b : at)
    b = Box{40 * u(rng), 40 * u(rng),         0, 1 + 4 * u(rng), 0.5 + 2 * u(rng),
            1 + u(rng),  6.28 * u(rng) - 3.14};
  for (int t = 0; t < frames; ++t) {
    for (int k = 0; k < objects; ++k) {
      Box& b = at[k];
      b.x += u(rng) - 0.5, b.y += u(rng) - 0.5;
      GroundTruthObject g;
      g.track_id = k;
      g.category = categories[k % 6];
      g.box = b;
      g.image_box = image_of(b);
      g.occlusion = static_cast<int>(rng() % 4);
      g.truncation = u(rng) < 0.1 ? 1 : 0;
      s.gt[t].push_back(g);
      for (int copy = 0; copy < 1 + static_cast<int>(rng() % 2); ++copy) {
        if (u(rng) < 0.2) continue;
        TrackedObject o;
        o.track_id = 1000 + k + 100 * static_cast<int>(rng() % 3) + 1000 * copy;
        o.category = categories[(k + (u(rng) < 0.1)) % 6];
        o.box = b;
        if (u(rng) < 0.7) o.box.x += 1.5 * (u(rng) - 0.5), o.box.y += 1.5 * (u(rng) - 0.5);
        o.image_box = image_of(o.box);
        s.tracks[t].push_back(o);
      }
    }
    if (t % 3 == 0) {
      GroundTruthObject region;
      region.track_id = -1;
      region.category = Category::DontCare;
      region.box = Box{40 * u(rng), 40 * u(rng), 0, 3, 3, 2, 0};
      region.image_box = image_of(region.box);
      s.gt[t].push_back(region);
    }
  }
  return s;
}

TEST(DenseEquivalence, RandomDenseScenes) {
  std::mt19937 rng(21);
  std::size_t cells = 0;
  for (int trial = 0; trial < 24; ++trial) {
    const RandomScene scene = random_scene(rng, 12, 20 + 10 * (trial % 4));
    const SequenceView view{"random", scene.gt, scene.tracks};
    const Protocol protocol = trial % 2 == 0 ? kitti_protocol() : vod_protocol();
    for (SimilarityKind kind : {SimilarityKind::ImageIou, SimilarityKind::BevIou,
                                SimilarityKind::Iou3d, SimilarityKind::CenterDistance}) {
      EvalSettings s = default_settings(protocol);
      s.similarity.kind = kind;
      s.similarity.zero_distance = 1 + trial % 4;
      s.min_height = trial % 3 == 0 ? -1 : 25;
      for (Category cls : s.classes)
        cells += expect_same_as_dense(view, cls, s,
                                      "trial " + std::to_string(trial) + " " +
                                          std::string(similarity_name(kind)) + " " +
                                          std::string(category_name(cls)));
    }
  }
  EXPECT_GT(cells, 10000u);
}

}  // namespace
}  // namespace motbench
