#pragma once
// Test support for the fidelity tests against the reference tracker outputs: compares a
// tracker's rows with a reference file (same boxes per frame to a tolerance, same grouping into
// tracks).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/data/sequence.hpp"
#include "core/data/tracking_results_file.hpp"
#include "core/datasets/dataset_catalogue.hpp"
#include "core/geometry/frames.hpp"
#include "support/paths.hpp"
#include "trackers/tracker_factory.hpp"

namespace motbench::test {

// The ten sequences of the usual KITTI training split.
inline const std::vector<std::string>& kitti_training_split() {
  static const std::vector<std::string> names = {"0000", "0002", "0003", "0004", "0005",
                                                 "0007", "0009", "0011", "0017", "0020"};
  return names;
}

// One output row in the KITTI camera frame: id and box (h w l x y z rotation_y).
struct ReferenceRow {
  int id = 0;
  double v[7] = {};
};

inline ReferenceRow row_of(const TrackedObject& o) {
  const KittiCameraBox k = to_kitti_camera(o.box);
  return ReferenceRow{o.track_id, {k.h, k.w, k.l, k.x, k.y, k.z, k.rotation_y}};
}

// Whether `o` is of `category` (nothing: every class).
inline bool of_class(const TrackedObject& o, std::optional<Category> category) {
  return !category || o.category == *category;
}

// The rows of one class (nothing: every class), frame by frame.
inline std::vector<std::vector<ReferenceRow>> rows_of_class(const PerFrame<TrackedObject>& frames,
                                                            std::optional<Category> category) {
  std::vector<std::vector<ReferenceRow>> rows(frames.size());
  for (std::size_t f = 0; f < frames.size(); ++f)
    for (const TrackedObject& o : frames[f])
      if (of_class(o, category)) rows[f].push_back(row_of(o));
  return rows;
}

// A tracker's output file (a reference run's or ours, KITTI camera frame, score last), read by
// the library's reader of results files with its row checks and its track-id rule.
inline PerFrame<TrackedObject> read_tracker_output(const std::string& path,
                                                   std::size_t num_frames) {
  return read_tracking_results(path, num_frames, FileConvention::KittiCamera);
}

inline std::vector<std::vector<ReferenceRow>> read_reference_rows(const std::string& path,
                                                                  std::size_t num_frames) {
  return rows_of_class(read_tracker_output(path, num_frames), std::nullopt);
}

inline bool same_box(const ReferenceRow& a, const ReferenceRow& b, double tol) {
  for (int k = 0; k < 6; ++k)
    if (std::abs(a.v[k] - b.v[k]) > tol) return false;
  const double d = std::remainder(a.v[6] - b.v[6], 2 * std::numbers::pi);
  return std::abs(d) <= tol;
}

// Compares per frame: same number of rows, every reference box matched by one of ours within
// `tol`, and the reference ids and ours in one-to-one correspondence over the whole sequence.
// Returns an empty string when they agree, else the first few differences.
inline std::string compare_with_reference(const std::vector<std::vector<ReferenceRow>>& reference,
                                          const std::vector<std::vector<ReferenceRow>>& ours,
                                          double tol) {
  std::ostringstream out;
  int problems = 0;
  std::map<int, int> ref_to_ours, ours_to_ref;
  auto report = [&](std::size_t frame, const std::string& what) {
    if (problems++ < 5) out << "frame " << frame << ": " << what << "\n";
  };
  for (std::size_t f = 0; f < reference.size(); ++f) {
    const auto& ref = reference[f];
    const auto& mine = ours[f];
    if (ref.size() != mine.size())
      report(f, "reference has " + std::to_string(ref.size()) + " rows, ours " +
                    std::to_string(mine.size()));
    std::vector<bool> used(mine.size(), false);
    for (const auto& r : ref) {
      std::size_t hit = mine.size();
      for (std::size_t k = 0; k < mine.size() && hit == mine.size(); ++k)
        if (!used[k] && same_box(r, mine[k], tol)) hit = k;
      if (hit == mine.size()) {
        std::ostringstream row;
        row << "reference id " << r.id << " box";
        for (double v : r.v) row << ' ' << v;
        report(f, row.str() + " not found");
        continue;
      }
      used[hit] = true;
      const int m = mine[hit].id;
      const auto [a, fresh_a] = ref_to_ours.emplace(r.id, m);
      const auto [b, fresh_b] = ours_to_ref.emplace(m, r.id);
      if (a->second != m || b->second != r.id)
        report(f, "reference id " + std::to_string(r.id) + " and our id " + std::to_string(m) +
                      " group differently");
    }
  }
  if (problems > 5) out << "... " << problems << " differences in all\n";
  return out.str();
}

// --- Rows with their image boxes, for trackers that write their own 2D box (CasTrack projects
// its 3D box through P2 instead of copying the detector's).

struct ReferenceRowWithImage {
  ReferenceRow row;
  ImageBox image;  // x1 y1 x2 y2, columns 7-10 of a KITTI tracking row
};

// The rows of one class (nothing: every class) with their image boxes (absent ones read as all
// zero).
inline std::vector<std::vector<ReferenceRowWithImage>> rows_with_image_boxes(
    const PerFrame<TrackedObject>& frames, std::optional<Category> category) {
  std::vector<std::vector<ReferenceRowWithImage>> rows(frames.size());
  for (std::size_t f = 0; f < frames.size(); ++f)
    for (const TrackedObject& o : frames[f])
      if (of_class(o, category)) rows[f].push_back({row_of(o), o.image_box.value_or(ImageBox{})});
  return rows;
}

inline std::vector<std::vector<ReferenceRowWithImage>> read_reference_rows_with_image_boxes(
    const std::string& path, std::size_t num_frames) {
  return rows_with_image_boxes(read_tracker_output(path, num_frames), std::nullopt);
}

inline std::vector<std::vector<ReferenceRow>> without_image_boxes(
    const std::vector<std::vector<ReferenceRowWithImage>>& frames) {
  std::vector<std::vector<ReferenceRow>> rows(frames.size());
  for (std::size_t f = 0; f < frames.size(); ++f)
    for (const auto& r : frames[f]) rows[f].push_back(r.row);
  return rows;
}

inline bool same_image_box(const ImageBox& a, const ImageBox& b, double tol) {
  return std::abs(a.x1 - b.x1) <= tol && std::abs(a.y1 - b.y1) <= tol &&
         std::abs(a.x2 - b.x2) <= tol && std::abs(a.y2 - b.y2) <= tol;
}

struct ImageBoxComparison {
  std::size_t matching_rows = 0;  // reference rows with a row of ours of the same 3D and 2D box
  std::string differences;        // the first few reference rows without one; empty if none
};

// Per frame, every reference row looks for a distinct row of ours with the same 3D box (tol)
// and the same image box (image_tol). Grouping into tracks is compare_with_reference's part.
inline ImageBoxComparison compare_image_boxes(
    const std::vector<std::vector<ReferenceRowWithImage>>& reference,
    const std::vector<std::vector<ReferenceRowWithImage>>& ours, double tol, double image_tol) {
  ImageBoxComparison result;
  std::ostringstream out;
  std::size_t problems = 0;
  for (std::size_t f = 0; f < reference.size(); ++f) {
    const auto& mine = f < ours.size() ? ours[f] : std::vector<ReferenceRowWithImage>{};
    std::vector<bool> used(mine.size(), false);
    for (const auto& r : reference[f]) {
      std::size_t hit = mine.size();
      for (std::size_t k = 0; k < mine.size() && hit == mine.size(); ++k)
        if (!used[k] && same_box(r.row, mine[k].row, tol) &&
            same_image_box(r.image, mine[k].image, image_tol))
          hit = k;
      if (hit < mine.size()) {
        used[hit] = true;
        ++result.matching_rows;
      } else if (problems++ < 5) {
        out << "frame " << f << ": reference id " << r.row.id << " image box " << r.image.x1 << ' '
            << r.image.y1 << ' ' << r.image.x2 << ' ' << r.image.y2
            << " has no row of ours with the same 3D and 2D box\n";
      }
    }
  }
  if (problems > 5) out << "... " << problems << " rows in all\n";
  result.differences = out.str();
  return result;
}

// --- Scores, for trackers whose reported score is not simply the matched detection's
// (SimpleTrack decays the score of a tentative track reported on its prediction).

// The scores of one class (nothing: every class), parallel to rows_of_class.
inline std::vector<std::vector<double>> scores_of_class(const PerFrame<TrackedObject>& frames,
                                                        std::optional<Category> category) {
  std::vector<std::vector<double>> scores(frames.size());
  for (std::size_t f = 0; f < frames.size(); ++f)
    for (const TrackedObject& o : frames[f])
      if (of_class(o, category)) scores[f].push_back(o.score);
  return scores;
}

struct ScoreComparison {
  std::size_t matching_rows = 0;  // reference rows with a row of ours of the same box and score
  std::string differences;        // the first few reference rows without one; empty if none
};

// Per frame, every reference row looks for a distinct row of ours with the same box (tol) and
// the same score (score_tol); rows and scores are parallel per frame.
inline ScoreComparison compare_scores(const std::vector<std::vector<ReferenceRow>>& reference,
                                      const std::vector<std::vector<double>>& reference_scores,
                                      const std::vector<std::vector<ReferenceRow>>& ours,
                                      const std::vector<std::vector<double>>& our_scores,
                                      double tol, double score_tol) {
  ScoreComparison result;
  std::ostringstream out;
  std::size_t problems = 0;
  for (std::size_t f = 0; f < reference.size(); ++f) {
    const auto& mine = f < ours.size() ? ours[f] : std::vector<ReferenceRow>{};
    std::vector<bool> used(mine.size(), false);
    for (std::size_t i = 0; i < reference[f].size(); ++i) {
      const ReferenceRow& r = reference[f][i];
      std::size_t hit = mine.size();
      for (std::size_t k = 0; k < mine.size() && hit == mine.size(); ++k)
        if (!used[k] && same_box(r, mine[k], tol) &&
            std::abs(reference_scores[f][i] - our_scores[f][k]) <= score_tol)
          hit = k;
      if (hit < mine.size()) {
        used[hit] = true;
        ++result.matching_rows;
      } else if (problems++ < 5) {
        out << "frame " << f << ": reference id " << r.id << " score " << reference_scores[f][i]
            << " has no row of ours with the same box and score\n";
      }
    }
  }
  if (problems > 5) out << "... " << problems << " rows in all\n";
  result.differences = out.str();
  return result;
}

// --- A whole reference run: `preset` + kitti-pointrcnn over the training split, one class
// compared with reference/trackers/<reference>/<Class>/<sequence>.txt — boxes and grouping
// (compare_with_reference), boxes with scores (compare_scores) and with image boxes
// (compare_image_boxes), as gtest expectations.

struct ReferenceRunCounts {
  std::size_t reference_rows = 0;
  std::size_t matching_rows = 0;  // reference rows with a row of ours of the same box and score
  std::size_t matching_image_rows = 0;  // ... of the same 3D box and image box
};

inline ReferenceRunCounts check_reference_run(const std::string& preset,
                                              const std::string& reference, Category category,
                                              double tol) {
  const std::string class_dir =
      reference_dir() + "/trackers/" + reference + "/" + std::string(kitti_type_name(category));
  const auto dataset = open_dataset("kitti", data_dir());
  MultiClassTracker tracker = build_tracker(preset, "kitti-pointrcnn");
  ReferenceRunCounts counts;
  for (const std::string& seq : kitti_training_split()) {
    const Sequence sequence = dataset->load(seq, {"pointrcnn"});
    const PerFrame<TrackedObject> out = tracker.run(sequence, "pointrcnn");
    const std::string path = class_dir + "/" + seq + ".txt";
    const PerFrame<TrackedObject> reference_run = read_tracker_output(path, sequence.num_frames());
    const auto expected = rows_of_class(reference_run, std::nullopt);
    const auto ours = rows_of_class(out, category);
    for (const auto& f : expected) counts.reference_rows += f.size();
    EXPECT_EQ(compare_with_reference(expected, ours, tol), "") << "sequence " << seq;
    const auto scored = compare_scores(expected, scores_of_class(reference_run, std::nullopt), ours,
                                       scores_of_class(out, category), tol, tol);
    EXPECT_EQ(scored.differences, "") << "sequence " << seq;
    counts.matching_rows += scored.matching_rows;
    const auto images = compare_image_boxes(rows_with_image_boxes(reference_run, std::nullopt),
                                            rows_with_image_boxes(out, category), tol, tol);
    EXPECT_EQ(images.differences, "") << "sequence " << seq;
    counts.matching_image_rows += images.matching_rows;
  }
  return counts;
}

}  // namespace motbench::test
