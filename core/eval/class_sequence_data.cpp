#include "core/eval/class_sequence_data.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "core/io/input_error.hpp"

namespace motbench {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// The similarity at which the preprocessing matching accepts a pair (TrackEval: 0.5).
constexpr double kMatchThreshold = 0.5;
// View-of-Delft: a DontCare box forgives a tracker box whose (h, w, l, x, y, z) is within
// 1 m, i.e. Euclidean similarity with zero distance 2 m above 0.5.
constexpr double kNearbyZeroDistance = 2.0;

struct FrameBuffers {
  std::vector<const GroundTruthObject*> gt, regions;
  std::vector<const TrackedObject*> tracks;
  std::vector<GroundTruthObject> rounded_gt;  // copies with rounded boxes (camera_frame_decimals)
  std::vector<TrackedObject> rounded_tracks;
  std::vector<GroundTruthObject> rounded_regions;
  std::vector<char> gt_is_distractor, remove_track, matched;
  std::vector<Eigen::Index> keep_rows, keep_cols;
  std::vector<int> kept_row, kept_col;  // each candidate's index among the kept ones, or -1
  std::vector<AssignedPair> nonzero;    // the frame's cells of nonzero similarity
  std::vector<double> values;           // and their similarities
  std::vector<int> sorted_ids;
  std::vector<int> gt_index, track_index;  // each object's index in its frame (KeptObjects)
  std::vector<double> matching;            // the matching's cost of each nonzero cell
  MinCostMatching solver;
};

bool is_distractor(Category c, const std::vector<Category>& distractors) {
  return std::find(distractors.begin(), distractors.end(), c) != distractors.end();
}

bool too_hidden(const GroundTruthObject& g, const Protocol& p) {
  if (g.occlusion > p.max_occlusion + kEps) return true;
  return p.max_truncation && static_cast<int>(g.truncation) > *p.max_truncation + kEps;
}

void hwlxyz(const Box& b, double out[6]) {
  out[0] = b.h, out[1] = b.w, out[2] = b.l, out[3] = b.x, out[4] = b.y, out[5] = b.z;
}

bool in_ignore_region(const TrackedObject& t, const std::vector<const GroundTruthObject*>& regions,
                      IgnoreRule rule) {
  if (rule == IgnoreRule::ImageRegion) {
    if (!t.image_box) return false;
    for (const GroundTruthObject* r : regions)
      if (r->image_box && image_box_ioa(*t.image_box, *r->image_box) > 0.5 + kEps) return true;
    return false;
  }
  double a[6], b[6];
  hwlxyz(t.box, a);
  for (const GroundTruthObject* r : regions) {
    hwlxyz(r->box, b);
    if (euclidean_similarity(a, b, 6, kNearbyZeroDistance) > 0.5 + kEps) return true;
  }
  return false;
}

// The similarity of a cell the matching took (one of buf.nonzero, which are by row, then column).
double similarity_of(const FrameBuffers& buf, const AssignedPair& m) {
  const auto it = std::lower_bound(buf.nonzero.begin(), buf.nonzero.end(), m,
                                   [](const AssignedPair& a, const AssignedPair& b) {
                                     return a.row < b.row || (a.row == b.row && a.col < b.col);
                                   });
  return buf.values[static_cast<std::size_t>(it - buf.nonzero.begin())];
}

// Marks in buf.remove_track the tracker boxes the protocol removes in this frame.
void mark_removed_tracks(FrameBuffers& buf, const EvalSettings& s) {
  const auto ng = static_cast<Eigen::Index>(buf.gt.size()),
             nt = static_cast<Eigen::Index>(buf.tracks.size());
  buf.remove_track.assign(static_cast<std::size_t>(nt), 0);
  std::vector<char>& matched = buf.matched;
  matched.assign(static_cast<std::size_t>(nt), 0);
  if (ng > 0 && nt > 0) {
    // The solver minimises: the similarities below the threshold zeroed, negated.
    const auto matching_cost = [](double v) { return -(v < kMatchThreshold - kEps ? 0.0 : v); };
    buf.matching.clear();
    for (double v : buf.values) buf.matching.push_back(matching_cost(v));
    for (const AssignedPair& m : buf.solver.solve_cells(static_cast<int>(ng), static_cast<int>(nt),
                                                        buf.nonzero, buf.matching, -0.0)) {
      if (!(-matching_cost(similarity_of(buf, m)) > 0 + kEps)) continue;
      matched[m.col] = 1;
      const GroundTruthObject& g = *buf.gt[m.row];
      if (buf.gt_is_distractor[m.row] || too_hidden(g, s.protocol)) buf.remove_track[m.col] = 1;
    }
  }
  for (Eigen::Index j = 0; j < nt; ++j) {
    if (matched[j]) continue;
    const TrackedObject& t = *buf.tracks[j];
    const bool too_small = t.image_box && t.image_box->height() <= s.min_height + kEps;
    if (too_small || in_ignore_region(t, buf.regions, s.protocol.ignore_rule))
      buf.remove_track[j] = 1;
  }
}

// The nonzero cells in the kept rows and columns, renumbered, and their values (the maps from
// candidate to kept index are monotone, so the cells stay by row, then column).
void keep_nonzero(FrameBuffers& buf, ClassSequenceData& data) {
  // Everything kept (most frames): the cells as they are.
  if (buf.keep_rows.size() == buf.gt.size() && buf.keep_cols.size() == buf.tracks.size()) {
    data.nonzero_cells.insert(data.nonzero_cells.end(), buf.nonzero.begin(), buf.nonzero.end());
    data.nonzero_values.insert(data.nonzero_values.end(), buf.values.begin(), buf.values.end());
    return;
  }
  const auto index = [](const std::vector<Eigen::Index>& keep, Eigen::Index n,
                        std::vector<int>& map) {
    map.assign(static_cast<std::size_t>(n), -1);
    for (std::size_t k = 0; k < keep.size(); ++k)
      map[static_cast<std::size_t>(keep[k])] = static_cast<int>(k);
  };
  index(buf.keep_rows, static_cast<Eigen::Index>(buf.gt.size()), buf.kept_row);
  index(buf.keep_cols, static_cast<Eigen::Index>(buf.tracks.size()), buf.kept_col);
  for (std::size_t k = 0; k < buf.nonzero.size(); ++k) {
    const AssignedPair& c = buf.nonzero[k];
    const int i = buf.kept_row[static_cast<std::size_t>(c.row)],
              j = buf.kept_col[static_cast<std::size_t>(c.col)];
    if (i < 0 || j < 0) continue;
    data.nonzero_cells.push_back({i, j});
    data.nonzero_values.push_back(buf.values[k]);
  }
}

// Points the frame's objects at copies whose boxes are rounded as the protocol's files round them.
void round_boxes(FrameBuffers& buf, int decimals) {
  auto redirect = [decimals](auto& pointers, auto& copies) {
    copies.clear();
    copies.reserve(pointers.size());
    for (const auto* p : pointers) {
      copies.push_back(*p);
      copies.back().box = camera_frame_rounded(p->box, decimals);
    }
    for (std::size_t k = 0; k < pointers.size(); ++k) pointers[k] = &copies[k];
  };
  redirect(buf.gt, buf.rounded_gt);
  redirect(buf.tracks, buf.rounded_tracks);
  std::vector<GroundTruthObject>& regions = buf.rounded_regions;
  redirect(buf.regions, regions);
}

// Relabels ids (all >= 0) to 0 … n-1 in ascending order; returns n. Track ids are mostly small
// numbers, so a table over 0 … max id replaces sorting every occurrence; sparse ids are sorted.
int relabel(std::vector<std::vector<int>>& ids_per_frame) {
  std::size_t occurrences = 0;
  int max_id = -1;
  for (const auto& ids : ids_per_frame) {
    occurrences += ids.size();
    for (int id : ids) max_id = std::max(max_id, id);
  }
  const auto range = static_cast<std::size_t>(max_id) + 1;
  if (range <= 4 * occurrences + 1024) {
    std::vector<int> label(range, -1);
    for (const auto& ids : ids_per_frame)
      for (int id : ids) label[static_cast<std::size_t>(id)] = 0;
    int n = 0;
    for (int& l : label)
      if (l == 0) l = n++;
    for (auto& ids : ids_per_frame)
      for (int& id : ids) id = label[static_cast<std::size_t>(id)];
    return n;
  }
  std::vector<int> unique;
  unique.reserve(occurrences);
  for (const auto& ids : ids_per_frame) unique.insert(unique.end(), ids.begin(), ids.end());
  std::sort(unique.begin(), unique.end());
  unique.erase(std::unique(unique.begin(), unique.end()), unique.end());
  for (auto& ids : ids_per_frame)
    for (int& id : ids)
      id = static_cast<int>(std::lower_bound(unique.begin(), unique.end(), id) - unique.begin());
  return static_cast<int>(unique.size());
}

void check_unique(const std::vector<int>& ids, std::vector<int>& sorted, std::string_view sequence,
                  std::size_t frame, const char* side) {
  sorted.assign(ids.begin(), ids.end());
  std::sort(sorted.begin(), sorted.end());
  const auto dup = std::adjacent_find(sorted.begin(), sorted.end());
  if (dup != sorted.end())
    throw InputError(std::string(sequence), fmt::format("frame {}", frame), "id",
                     fmt::format("{} id {} occurs more than once in one frame", side, *dup));
}

// Each candidate object's index in its frame (KeptObjects), taken before round_boxes points the
// candidates at copies.
void record_sources(const SequenceView& seq, std::size_t t, FrameBuffers& buf) {
  buf.gt_index.clear(), buf.track_index.clear();
  for (const GroundTruthObject* g : buf.gt)
    buf.gt_index.push_back(static_cast<int>(g - seq.ground_truth[t].data()));
  for (const TrackedObject* o : buf.tracks)
    buf.track_index.push_back(static_cast<int>(o - seq.tracks[t].data()));
}

}  // namespace

void ClassSequenceData::similarity(std::size_t t, ScoreMatrix& out) const {
  out.setZero(static_cast<Eigen::Index>(gt_ids[t].size()),
              static_cast<Eigen::Index>(tracker_ids[t].size()));
  const std::span<const AssignedPair> cells = nonzero(t);
  const std::span<const double> values = nonzero_value(t);
  for (std::size_t k = 0; k < cells.size(); ++k) out(cells[k].row, cells[k].col) = values[k];
}

double ClassSequenceData::similarity_at(std::size_t t, int row, int col) const {
  const std::span<const AssignedPair> cells = nonzero(t);
  const auto it = std::lower_bound(cells.begin(), cells.end(), AssignedPair{row, col},
                                   [](const AssignedPair& a, const AssignedPair& b) {
                                     return a.row != b.row ? a.row < b.row : a.col < b.col;
                                   });
  if (it == cells.end() || it->row != row || it->col != col) return 0.0;
  return nonzero_value(t)[static_cast<std::size_t>(it - cells.begin())];
}

void ClassSequenceData::push_frame(const ScoreMatrix& sim) {
  for (const AssignedPair& c : nonzero_cells_of(sim)) {
    nonzero_cells.push_back(c);
    nonzero_values.push_back(sim(c.row, c.col));
  }
  nonzero_end.push_back(nonzero_cells.size());
}

ClassSequenceData preprocess(const SequenceView& seq, Category cls, const EvalSettings& s,
                             KeptObjects* kept) {
  const std::vector<Category> distractors = s.protocol.distractors(cls);
  const std::size_t num_frames = seq.num_frames();
  ClassSequenceData data;
  data.gt_ids.resize(num_frames);
  data.tracker_ids.resize(num_frames);
  data.nonzero_end.reserve(num_frames);
  FrameBuffers buf;
  if (kept) kept->gt.assign(num_frames, {}), kept->tracker.assign(num_frames, {});
  for (std::size_t t = 0; t < num_frames; ++t) {
    buf.gt.clear(), buf.regions.clear(), buf.tracks.clear(), buf.gt_is_distractor.clear();
    if (t < seq.ground_truth.size())
      for (const GroundTruthObject& g : seq.ground_truth[t]) {
        if (g.category == Category::DontCare) {
          buf.regions.push_back(&g);
        } else if (g.track_id >= 0 &&
                   (g.category == cls || is_distractor(g.category, distractors))) {
          buf.gt.push_back(&g);
          buf.gt_is_distractor.push_back(g.category != cls);
        }
      }
    if (t < seq.tracks.size())
      for (const TrackedObject& o : seq.tracks[t])
        if (o.track_id >= 0 && o.category == cls) buf.tracks.push_back(&o);
    if (kept) record_sources(seq, t, buf);
    if (s.protocol.camera_frame_decimals) round_boxes(buf, *s.protocol.camera_frame_decimals);
    fill_similarity_cells(s.similarity, buf.gt, buf.tracks, buf.nonzero, buf.values);
    mark_removed_tracks(buf, s);

    std::vector<Eigen::Index>& keep_rows = buf.keep_rows;
    std::vector<Eigen::Index>& keep_cols = buf.keep_cols;
    keep_rows.clear(), keep_cols.clear();
    for (std::size_t i = 0; i < buf.gt.size(); ++i) {
      const GroundTruthObject& g = *buf.gt[i];
      if (!buf.gt_is_distractor[i] && !too_hidden(g, s.protocol)) {
        keep_rows.push_back(static_cast<Eigen::Index>(i));
        data.gt_ids[t].push_back(g.track_id);
        if (kept) kept->gt[t].push_back(buf.gt_index[i]);
      }
    }
    for (std::size_t j = 0; j < buf.tracks.size(); ++j)
      if (!buf.remove_track[j]) {
        keep_cols.push_back(static_cast<Eigen::Index>(j));
        data.tracker_ids[t].push_back(buf.tracks[j]->track_id);
        if (kept) kept->tracker[t].push_back(buf.track_index[j]);
      }
    keep_nonzero(buf, data);
    data.nonzero_end.push_back(data.nonzero_cells.size());
    check_unique(data.tracker_ids[t], buf.sorted_ids, seq.name, t, "tracker");
    check_unique(data.gt_ids[t], buf.sorted_ids, seq.name, t, "ground-truth");
    data.num_gt_dets += static_cast<long>(data.gt_ids[t].size());
    data.num_tracker_dets += static_cast<long>(data.tracker_ids[t].size());
  }
  data.num_gt_ids = relabel(data.gt_ids);
  data.num_tracker_ids = relabel(data.tracker_ids);
  return data;
}

}  // namespace motbench
