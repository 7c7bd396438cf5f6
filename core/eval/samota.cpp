#include "core/eval/samota.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <string>

#include "core/assign/linear_assignment.hpp"
#include "core/geometry/overlap.hpp"
#include "core/io/ascii_case.hpp"

namespace motbench {

namespace {

// evaluate.py's num_sample_pts: 41 points, the first (recall 0) thrown away.
constexpr double kNumSamplePoints = 41.0;
constexpr double kNoThreshold = -10000;  // compute3rdPartyMetrics' default: keeps every track
// Weight base of the matching: evaluate.py's Munkres minimises the cost with gated cells at 1e9,
// i.e. it takes the most admissible pairs, then the least cost among them. max_cost − cost with
// this base ranks matchings the same way (a frame holds far fewer than 10^4 pairs).
constexpr double kMatchingBase = 1e4;

// evaluate.py's class names: the evaluated class, its neighbour (both loaded by substring) and
// the exact neighbour name that is ignored.
struct ClassNames {
  std::string name, neighbour;
};

ClassNames class_names(Category cls) {
  if (cls == Category::Car) return {"car", "van"};
  if (cls == Category::Pedestrian) return {"pedestrian", "person_sitting"};
  return {to_lower_ascii(category_name(cls)), ""};
}

// evaluate.py's `any(s in type for s in classes)`: a substring test.
bool loaded(const std::string& type, const ClassNames& names) {
  const auto has = [&](const std::string& s) {
    return !s.empty() && type.find(s) != std::string::npos;
  };
  return has(names.name) || has(names.neighbour) || has("dontcare");
}

// evaluate.py reads -1 -1 -1 -1 where a tracker has no image box.
ImageBox image_box_or_none(const std::optional<ImageBox>& b) {
  return b.value_or(ImageBox{-1, -1, -1, -1});
}

// evaluate.py's boxoverlap: over the union, or over a's area ("a": a DontCare region's share).
double box_overlap(const ImageBox& a, const ImageBox& b, bool over_a) {
  const double x1 = std::max(a.x1, b.x1), y1 = std::max(a.y1, b.y1);
  const double x2 = std::min(a.x2, b.x2), y2 = std::min(a.y2, b.y2);
  const double w = x2 - x1, h = y2 - y1;
  if (w <= 0. || h <= 0.) return 0.;
  const double inter = w * h;
  const double a_area = (a.x2 - a.x1) * (a.y2 - a.y1);
  if (over_a) return inter / a_area;
  const double b_area = (b.x2 - b.x1) * (b.y2 - b.y1);
  return inter / (a_area + b_area - inter);
}

struct GtRow {
  const GroundTruthObject* object;
  bool ignored;
};

// The ids of one side in order of first appearance.
struct AppearanceIndex {
  std::map<int, int> index;
  int of(int id) { return index.emplace(id, static_cast<int>(index.size())).first->second; }
};

}  // namespace

namespace {

using enum FieldKind;
using enum Combination;

constexpr FieldOf<SamotaValues> kValueFields[] = {
    stored_field<SamotaValues, &SamotaValues::threshold>(
        {"threshold", Real, AllSequences, true, false, "track mean score a track needs"}),
    stored_field<SamotaValues, &SamotaValues::recall_point>(
        {"recall_point", Fraction, AllSequences, true, false, "the recall the row stands for"}),
    stored_field<SamotaValues, &SamotaValues::smota>(
        {"sMOTA", Fraction, AllSequences, true, false, "MOTA scaled to the recall point"}),
    stored_field<SamotaValues, &SamotaValues::mota>(
        {"MOTA", Fraction, AllSequences, true, false, "1 - (FN + FP + IDS) / gt"}),
    stored_field<SamotaValues, &SamotaValues::motp>(
        {"MOTP", Fraction, AllSequences, true, false, "mean overlap of the matches"}),
    stored_field<SamotaValues, &SamotaValues::moda>(
        {"MODA", Fraction, AllSequences, true, false, "1 - (FN + FP) / gt"}),
    stored_field<SamotaValues, &SamotaValues::modp>(
        {"MODP", Fraction, AllSequences, true, false, "mean per-frame overlap"}),
    stored_field<SamotaValues, &SamotaValues::motal>(
        {"MOTAL", Fraction, AllSequences, true, false, "MOTA with log10(IDS)"}),
    stored_field<SamotaValues, &SamotaValues::recall>(
        {"recall", Fraction, AllSequences, true, false, "tp / (tp + fn)"}),
    stored_field<SamotaValues, &SamotaValues::precision>(
        {"precision", Fraction, AllSequences, true, false, "tp / (tp + fp)", "Prec"}),
    stored_field<SamotaValues, &SamotaValues::f1>(
        {"F1", Fraction, AllSequences, true, false, "harmonic mean of recall and precision"}),
    stored_field<SamotaValues, &SamotaValues::far>(
        {"FAR", Real, AllSequences, false, false, "fp per frame"}),
    stored_field<SamotaValues, &SamotaValues::mt>(
        {"MT", Fraction, AllSequences, true, false, "share of gt tracks tracked > 80 %"}),
    stored_field<SamotaValues, &SamotaValues::pt>(
        {"PT", Fraction, AllSequences, false, false, "share tracked 20-80 %"}),
    stored_field<SamotaValues, &SamotaValues::ml>(
        {"ML", Fraction, AllSequences, false, false, "share tracked < 20 %"}),
    stored_field<SamotaValues, &SamotaValues::tp>(
        {"tp", Count, AllSequences, true, false, "matches, ignored ones included", "TP"}),
    stored_field<SamotaValues, &SamotaValues::fp>(
        {"fp", Count, AllSequences, false, false, "unmatched tracker boxes", "FP"}),
    stored_field<SamotaValues, &SamotaValues::fn>(
        {"fn", Count, AllSequences, false, false, "unmatched gt boxes", "FN"}),
    stored_field<SamotaValues, &SamotaValues::itp>(
        {"itp", Count, AllSequences, true, false, "matches of ignored gt boxes"}),
    stored_field<SamotaValues, &SamotaValues::ifn>(
        {"ifn", Count, AllSequences, false, false, "ignored unmatched gt boxes"}),
    stored_field<SamotaValues, &SamotaValues::id_switches>(
        {"id_switches", Count, AllSequences, false, false, "identity switches", "IDS"}),
    stored_field<SamotaValues, &SamotaValues::fragments>(
        {"fragments", Count, AllSequences, false, false, "fragmentations", "FRAG"}),
    stored_field<SamotaValues, &SamotaValues::n_gt>(
        {"n_gt", Count, AllSequences, true, false, "gt boxes counted"}),
    stored_field<SamotaValues, &SamotaValues::n_igt>(
        {"n_igt", Count, AllSequences, true, false, "gt boxes ignored"}),
    stored_field<SamotaValues, &SamotaValues::n_tr>(
        {"n_tr", Count, AllSequences, true, false, "tracker boxes above the threshold"}),
    stored_field<SamotaValues, &SamotaValues::n_itr>(
        {"n_itr", Count, AllSequences, true, false, "tracker boxes ignored"}),
    stored_field<SamotaValues, &SamotaValues::n_gt_trajectories>(
        {"n_gt_trajectories", Count, AllSequences, true, false, "gt tracks"}),
    stored_field<SamotaValues, &SamotaValues::n_tr_trajectories>(
        {"n_tr_trajectories", Count, AllSequences, true, false, "tracker tracks"}),
};

// A value at the best threshold, as a summary field.
template <auto Member>
double best_of(const Samota& s) {
  return static_cast<double>(s.summary.best.*Member);
}

// The best-threshold value `name` of kValueFields as a summary field (its description).
template <auto Member>
constexpr FieldOf<Samota> best_field(std::string_view name) {
  for (const FieldOf<SamotaValues>& f : kValueFields)
    if (f.description.name == name) return {f.description, &best_of<Member>};
  throw "no such value field";  // a compile error in a constant expression
}

constexpr FieldOf<Samota> kFields[] = {
    {{"sAMOTA", Fraction, AllSequences, true, true,
      "AB3DMOT's scaled AMOTA: mean of sMOTA over its 40 recall points"},
     [](const Samota& s) { return s.summary.samota; }},
    {{"AMOTA", Fraction, AllSequences, true, false, "mean of MOTA over the recall points"},
     [](const Samota& s) { return s.summary.amota; }},
    {{"AMOTP", Fraction, AllSequences, true, false, "mean of MOTP over the recall points"},
     [](const Samota& s) { return s.summary.amotp; }},
    best_field<&SamotaValues::mota>("MOTA"),
    best_field<&SamotaValues::motp>("MOTP"),
    best_field<&SamotaValues::moda>("MODA"),
    best_field<&SamotaValues::recall>("recall"),
    best_field<&SamotaValues::precision>("precision"),
    best_field<&SamotaValues::f1>("F1"),
    best_field<&SamotaValues::mt>("MT"),
    best_field<&SamotaValues::pt>("PT"),
    best_field<&SamotaValues::ml>("ML"),
    best_field<&SamotaValues::tp>("tp"),
    best_field<&SamotaValues::fp>("fp"),
    best_field<&SamotaValues::fn>("fn"),
    best_field<&SamotaValues::id_switches>("id_switches"),
    best_field<&SamotaValues::fragments>("fragments"),
};

}  // namespace

std::span<const FieldOf<SamotaValues>> samota_value_fields() {
  return kValueFields;
}

MetricTable<Samota> samota_table() {
  return {"samota",
          "AB3DMOT's KITTI 3D MOT metrics (its evaluate.py): sAMOTA, AMOTA, AMOTP over recall "
          "points, CLEAR values at the best-MOTA threshold",
          kFields};
}

SamotaSettings default_samota_settings(SamotaDimension dimension) {
  SamotaSettings s;
  s.dimension = dimension;
  s.min_overlap = dimension == SamotaDimension::ThreeD ? 0.25 : 0.5;
  return s;
}

std::optional<SamotaDimension> parse_samota_dimension(std::string_view name) {
  const std::string n = to_lower_ascii(name);
  if (n == "3d") return SamotaDimension::ThreeD;
  if (n == "2d") return SamotaDimension::TwoD;
  return std::nullopt;
}

namespace {

// ---- loading: what evaluate.py's _loadData and the per-frame rules keep ----

class SequenceBuilder {
 public:
  SequenceBuilder(Category cls, const SamotaSettings& settings)
      : names_(class_names(cls)), settings_(settings) {}

  SamotaSequence build(const SequenceView& sequence) {
    const std::size_t n = sequence.num_frames();
    out_.num_frames = n + 1;  // evaluate.py: seqmap's last field − first + 1
    std::vector<std::vector<int>> trajectory_rows;
    for (std::size_t f = 0; f < n; ++f) {
      out_.gt_begin.push_back(static_cast<int>(out_.gt_ignored.size()));
      out_.tracker_begin.push_back(static_cast<int>(out_.tracker_score.size()));
      out_.pair_begin.push_back(static_cast<int>(out_.pairs.size()));
      add_frame(f < sequence.ground_truth.size() ? sequence.ground_truth[f]
                                                 : std::span<const GroundTruthObject>{},
                f < sequence.tracks.size() ? sequence.tracks[f] : std::span<const TrackedObject>{},
                trajectory_rows);
    }
    out_.gt_begin.push_back(static_cast<int>(out_.gt_ignored.size()));
    out_.tracker_begin.push_back(static_cast<int>(out_.tracker_score.size()));
    out_.pair_begin.push_back(static_cast<int>(out_.pairs.size()));
    for (const std::vector<int>& rows : trajectory_rows) {
      out_.trajectory_begin.push_back(static_cast<int>(out_.trajectory_rows.size()));
      out_.trajectory_rows.insert(out_.trajectory_rows.end(), rows.begin(), rows.end());
    }
    out_.trajectory_begin.push_back(static_cast<int>(out_.trajectory_rows.size()));
    out_.num_trajectories = static_cast<int>(trajectory_rows.size());
    out_.num_tracks = static_cast<int>(tracks_.index.size());
    return std::move(out_);
  }

 private:
  // evaluate.py's lower-case type of a tracker row, from its category.
  static const std::string& tracker_type(Category c) {
    static const auto names = [] {
      std::array<std::string, 7> out;
      for (std::size_t k = 0; k < out.size(); ++k)
        out[k] = to_lower_ascii(kitti_type_name(static_cast<Category>(k)));
      return out;
    }();
    return names[static_cast<std::size_t>(c)];
  }

  static std::string type_of(const GroundTruthObject& g) {
    return to_lower_ascii(g.type.empty() ? category_name(g.category) : std::string_view(g.type));
  }

  void add_frame(std::span<const GroundTruthObject> gt, std::span<const TrackedObject> tracks,
                 std::vector<std::vector<int>>& trajectory_rows) {
    std::vector<GtRow> kept_gt;
    std::vector<ImageBox> dontcare;
    for (const GroundTruthObject& g : gt) {
      const std::string type = type_of(g);
      if (!loaded(type, names_)) continue;
      if (type == "dontcare") {
        dontcare.push_back(image_box_or_none(g.image_box));
        continue;
      }
      if (g.track_id == -1) continue;
      const bool ignored = g.occlusion > settings_.max_occlusion ||
                           static_cast<int>(g.truncation) > settings_.max_truncation ||
                           type == names_.neighbour;
      kept_gt.push_back({&g, ignored});
    }
    std::vector<const TrackedObject*> kept_tracks;
    for (const TrackedObject& t : tracks) {
      const std::string& type = tracker_type(t.category);
      if (t.category == Category::DontCare || !loaded(type, names_) || t.track_id == -1) continue;
      kept_tracks.push_back(&t);
      out_.tracker_track.push_back(tracks_.of(t.track_id));
      out_.tracker_score.push_back(t.score);
      out_.tracker_forgivable.push_back(forgivable(t, type, dontcare));
    }
    for (const GtRow& g : kept_gt) {
      const int trajectory = trajectories_.of(g.object->track_id);
      if (trajectory == static_cast<int>(trajectory_rows.size())) trajectory_rows.emplace_back();
      trajectory_rows[static_cast<std::size_t>(trajectory)].push_back(
          static_cast<int>(out_.gt_ignored.size()));
      out_.gt_ignored.push_back(g.ignored);
    }
    add_pairs(kept_gt, kept_tracks);
  }

  // Ignored when unmatched: the neighbour class, too small, or mostly inside a DontCare region.
  bool forgivable(const TrackedObject& t, const std::string& type,
                  const std::vector<ImageBox>& dontcare) const {
    const ImageBox box = image_box_or_none(t.image_box);
    if (type == names_.neighbour || std::abs(box.y1 - box.y2) <= settings_.min_height) return true;
    return std::any_of(dontcare.begin(), dontcare.end(),
                       [&](const ImageBox& d) { return box_overlap(box, d, true) > 0.5; });
  }

  void add_pairs(const std::vector<GtRow>& gt, const std::vector<const TrackedObject*>& tracks) {
    const double max_gated_cost = 1 - settings_.min_overlap;
    for (std::size_t i = 0; i < gt.size(); ++i)
      for (std::size_t j = 0; j < tracks.size(); ++j) {
        const double overlap = settings_.dimension == SamotaDimension::ThreeD
                                   ? iou_3d(gt[i].object->box, tracks[j]->box)
                                   : box_overlap(image_box_or_none(gt[i].object->image_box),
                                                 image_box_or_none(tracks[j]->image_box), false);
        const double cost = 1 - overlap;
        if (cost <= max_gated_cost)
          out_.pairs.push_back({static_cast<int>(i), static_cast<int>(j), cost});
      }
  }

  ClassNames names_;
  SamotaSettings settings_;
  SamotaSequence out_;
  AppearanceIndex trajectories_, tracks_;
};

// ---- the passes: compute3rdPartyMetrics at one threshold ----

// Totals of one pass over all sequences, accumulated in evaluate.py's order.
struct PassTotals {
  long tp = 0, fp = 0, fn = 0, itp = 0, ifn = 0, n_gt = 0, n_igt = 0, n_tr = 0, n_itr = 0;
  long id_switches = 0, fragments = 0, mt = 0, pt = 0, ml = 0, ignored_trajectories = 0;
  long n_gt_trajectories = 0, n_tr_trajectories = 0, frames = 0;
  double total_cost = 0, modp_sum = 0;
  std::vector<double> scores;  // matched tracker scores (the first pass only)
};

// What evaluate.py changes in its loaded data from one pass to the next.
struct SequenceState {
  std::vector<char> ever_matched;   // per tracker row: tData.valid, never reset
  std::vector<double> track_score;  // per track: the mean score written back into every row
  std::vector<long> track_rows;
  bool averaged = false;
};

SequenceState initial_state(const SamotaSequence& s) {
  SequenceState st;
  st.ever_matched.assign(s.tracker_score.size(), 0);
  st.track_score.assign(static_cast<std::size_t>(s.num_tracks), 0);
  st.track_rows.assign(static_cast<std::size_t>(s.num_tracks), 0);
  for (int k : s.tracker_track) st.track_rows[static_cast<std::size_t>(k)] += 1;
  return st;
}

// evaluate.py's `sum(scores) / float(len(scores))` per track, in row order, written back: the
// first pass averages the scores as written; later passes average the copies of that mean again
// (which can move it by an ulp, and so drop a track at a threshold equal to its own mean).
void reaverage_scores(const SamotaSequence& s, SequenceState& st) {
  std::vector<double> sums(st.track_score.size(), 0.0);
  if (!st.averaged) {
    for (std::size_t r = 0; r < s.tracker_score.size(); ++r)
      sums[static_cast<std::size_t>(s.tracker_track[r])] += s.tracker_score[r];
  } else {
    for (std::size_t k = 0; k < sums.size(); ++k)
      for (long i = 0; i < st.track_rows[k]; ++i) sums[k] += st.track_score[k];
  }
  for (std::size_t k = 0; k < sums.size(); ++k)
    st.track_score[k] = sums[k] / static_cast<double>(st.track_rows[k]);
  st.averaged = true;
}

class PassRunner {
 public:
  // One sequence's frames at `threshold`; `assigned` receives each gt row's track or -1.
  void run(const SamotaSequence& s, SequenceState& st, double threshold, bool collect_scores,
           PassTotals& totals) {
    reaverage_scores(s, st);
    row_active_.resize(s.tracker_score.size());
    for (std::size_t r = 0; r < row_active_.size(); ++r)
      row_active_[r] = !(st.track_score[static_cast<std::size_t>(s.tracker_track[r])] < threshold);
    assigned_.assign(s.gt_ignored.size(), -1);
    const std::size_t frames = s.gt_begin.size() - 1;
    for (std::size_t f = 0; f < frames; ++f) run_frame(s, st, f, collect_scores, totals);
    totals.modp_sum += 1.0 * static_cast<double>(s.num_frames - frames);  // empty frames: 1
    totals.frames += static_cast<long>(s.num_frames);
    totals.n_gt_trajectories += s.num_trajectories;
    totals.n_tr_trajectories += s.num_tracks;
    count_trajectories(s, totals);
  }

 private:
  void run_frame(const SamotaSequence& s, SequenceState& st, std::size_t f, bool collect_scores,
                 PassTotals& totals) {
    const int g0 = s.gt_begin[f], ng = s.gt_begin[f + 1] - g0;
    const int t0 = s.tracker_begin[f], nt_all = s.tracker_begin[f + 1] - t0;
    if (ng == 0 && nt_all == 0) {
      totals.modp_sum += 1.0;
      return;
    }
    active_ = row_active_.data() + t0;
    long nt = 0;
    for (int j = 0; j < nt_all; ++j) nt += active_[j];
    match(s, f, ng, nt_all);
    long matched = 0, ignored_tp = 0, ignored_fn = 0, ignored_trackers = 0;
    double overlap_sum = 0;  // tmpc: overlaps of the matches that are not ignored
    for (int i = 0; i < ng; ++i) {
      const int j = row_to_col_[static_cast<std::size_t>(i)];
      const bool ignored = s.gt_ignored[static_cast<std::size_t>(g0 + i)];
      if (j < 0) {
        ignored_fn += ignored;
        continue;
      }
      const double overlap = 1 - cost_of(s, f, i, j);
      const std::size_t row = static_cast<std::size_t>(t0 + j);
      st.ever_matched[row] = 1;
      assigned_[static_cast<std::size_t>(g0 + i)] = s.tracker_track[row];
      totals.total_cost += overlap;
      matched += 1;
      if (collect_scores)
        totals.scores.push_back(st.track_score[static_cast<std::size_t>(s.tracker_track[row])]);
      if (ignored)
        ignored_tp += 1;
      else
        overlap_sum += overlap;
    }
    for (int j = 0; j < nt_all; ++j) {
      const std::size_t row = static_cast<std::size_t>(t0 + j);
      if (active_[j] && s.tracker_forgivable[row] && !st.ever_matched[row]) ignored_trackers += 1;
    }
    // A matched tracker box is never forgiven (it is valid), so evaluate.py's "ignored pairs"
    // are always 0 here.
    const long tp = matched - ignored_tp;
    totals.tp += matched;  // evaluate.py's tp includes the ignored true positives
    totals.itp += ignored_tp;
    totals.n_gt += ng - ignored_fn - ignored_tp;
    totals.n_igt += ignored_fn + ignored_tp;
    totals.n_itr += ignored_trackers;
    totals.n_tr += nt;
    totals.fn += ng - matched - ignored_fn;
    totals.ifn += ignored_fn;
    totals.fp += nt - tp - ignored_trackers - ignored_tp;
    totals.modp_sum += tp != 0 ? overlap_sum / static_cast<double>(tp) : 1.0;
  }

  double cost_of(const SamotaSequence& s, std::size_t f, int gt, int tracker) const {
    for (int p = s.pair_begin[f]; p < s.pair_begin[f + 1]; ++p) {
      const SamotaPair& q = s.pairs[static_cast<std::size_t>(p)];
      if (q.gt == gt && q.tracker == tracker) return q.cost;
    }
    return 1;
  }

  // row_to_col_ for the frame's gt rows: the admissible pairs of active tracker boxes, most
  // pairs first, then least cost. When no two such pairs share a box, they are the answer.
  void match(const SamotaSequence& s, std::size_t f, int ng, int nt) {
    row_to_col_.assign(static_cast<std::size_t>(ng), -1);
    candidates_.clear();
    bool conflict = false;
    col_used_.assign(static_cast<std::size_t>(nt), 0);
    for (int p = s.pair_begin[f]; p < s.pair_begin[f + 1]; ++p) {
      const SamotaPair& q = s.pairs[static_cast<std::size_t>(p)];
      if (!active_[q.tracker]) continue;
      candidates_.push_back({q.gt, q.tracker, q.cost});
      int& r = row_to_col_[static_cast<std::size_t>(q.gt)];
      char& c = col_used_[static_cast<std::size_t>(q.tracker)];
      if (r >= 0 || c) conflict = true;
      r = q.tracker, c = 1;
    }
    if (conflict) solve_gated_assignment(candidates_, ng, nt, kMatchingBase, row_to_col_, ws_);
  }

  // MT / PT / ML, id switches and fragmentations over the gt trajectories, as evaluate.py counts
  // them (a trajectory's entries are its frames, ignored ones included).
  void count_trajectories(const SamotaSequence& s, PassTotals& totals) const {
    for (int t = 0; t < s.num_trajectories; ++t) {
      const int b = s.trajectory_begin[static_cast<std::size_t>(t)];
      const int len = s.trajectory_begin[static_cast<std::size_t>(t) + 1] - b;
      const auto g = [&](int k) {
        return assigned_[static_cast<std::size_t>(
            s.trajectory_rows[static_cast<std::size_t>(b + k)])];
      };
      const auto ign = [&](int k) {
        return s.gt_ignored[static_cast<std::size_t>(
                   s.trajectory_rows[static_cast<std::size_t>(b + k)])] != 0;
      };
      long ignored = 0, unassigned = 0;
      for (int k = 0; k < len; ++k) ignored += ign(k), unassigned += g(k) == -1;
      if (ignored == len) {
        totals.ignored_trajectories += 1;
        continue;
      }
      if (unassigned == len) {
        totals.ml += 1;
        continue;
      }
      int last_id = g(0);
      long tracked = g(0) >= 0 ? 1 : 0;
      int f = 0;
      for (f = 1; f < len; ++f) {
        if (ign(f)) {
          last_id = -1;
          continue;
        }
        if (last_id != g(f) && last_id != -1 && g(f) != -1 && g(f - 1) != -1)
          totals.id_switches += 1;
        if (f < len - 1 && g(f - 1) != g(f) && last_id != -1 && g(f) != -1 && g(f + 1) != -1)
          totals.fragments += 1;
        if (g(f) != -1) {
          tracked += 1;
          last_id = g(f);
        }
      }
      // evaluate.py's "last frame" check reads the loop variable after the loop: len − 1.
      f = len - 1;
      if (len > 1 && g(f - 1) != g(f) && last_id != -1 && g(f) != -1 && !ign(f))
        totals.fragments += 1;
      const double ratio = static_cast<double>(tracked) / static_cast<double>(len - ignored);
      if (ratio > 0.8)
        totals.mt += 1;
      else if (ratio < 0.2)
        totals.ml += 1;
      else
        totals.pt += 1;
    }
  }

  std::vector<char> row_active_, col_used_;  // per tracker row: its track is kept
  const char* active_ = nullptr;             // the frame's part of row_active_
  std::vector<int> row_to_col_, assigned_;
  std::vector<AssignmentPair> candidates_;
  AssignmentWorkspace ws_;
};

// compute3rdPartyMetrics' final formulas; `recall_point` is its recall_thres (sMOTA's scale).
SamotaValues finalise(const PassTotals& t, double threshold, double recall_point) {
  SamotaValues v;
  v.threshold = threshold, v.recall_point = recall_point;
  v.tp = t.tp, v.fp = t.fp, v.fn = t.fn, v.itp = t.itp, v.ifn = t.ifn;
  v.id_switches = t.id_switches, v.fragments = t.fragments;
  v.n_gt = t.n_gt, v.n_igt = t.n_igt, v.n_tr = t.n_tr, v.n_itr = t.n_itr;
  v.n_gt_trajectories = t.n_gt_trajectories, v.n_tr_trajectories = t.n_tr_trajectories;
  const long counted = t.n_gt_trajectories - t.ignored_trajectories;
  if (counted != 0) {
    v.mt = static_cast<double>(t.mt) / static_cast<double>(counted);
    v.pt = static_cast<double>(t.pt) / static_cast<double>(counted);
    v.ml = static_cast<double>(t.ml) / static_cast<double>(counted);
  }
  if (t.fp + t.tp != 0 && t.tp + t.fn != 0) {
    v.recall = static_cast<double>(t.tp) / static_cast<double>(t.tp + t.fn);
    v.precision = static_cast<double>(t.tp) / static_cast<double>(t.fp + t.tp);
  }
  if (v.recall + v.precision != 0) v.f1 = 2. * (v.precision * v.recall) / (v.precision + v.recall);
  const double frames = static_cast<double>(t.frames);
  v.far = static_cast<double>(t.fp) / frames;
  const double n_gt = static_cast<double>(t.n_gt);
  const long errors = t.fn + t.fp + t.id_switches;
  if (t.n_gt == 0) {
    v.mota = v.moda = v.smota = v.motal = -std::numeric_limits<double>::infinity();
  } else {
    v.mota = 1 - static_cast<double>(errors) / n_gt;
    v.moda = 1 - static_cast<double>(t.fn + t.fp) / n_gt;
    v.smota =
        std::min(1.0, std::max(0.0, 1 - (static_cast<double>(errors) - (1 - recall_point) * n_gt) /
                                            (recall_point * n_gt)));
    const double id_term =
        t.id_switches == 0 ? 0.0 : std::log10(static_cast<double>(t.id_switches));
    v.motal = t.id_switches == 0 ? v.mota : 1 - (static_cast<double>(t.fn + t.fp) + id_term) / n_gt;
  }
  v.motp = t.tp == 0 ? 0 : t.total_cost / static_cast<double>(t.tp);
  v.modp = t.modp_sum / frames;
  return v;
}

struct Threshold {
  double score, recall;
};

// evaluate.py's getThresholds: walks the matched scores from the highest, taking a score when
// its recall is nearer the next recall point than the following score's; always takes the last
// score; drops the first (recall 0).
std::vector<Threshold> recall_thresholds(std::vector<double> scores, long num_gt) {
  std::sort(scores.begin(), scores.end(), std::greater<>());
  std::vector<Threshold> out;
  double current = 0;
  const double n = static_cast<double>(num_gt);
  for (std::size_t i = 0; i < scores.size(); ++i) {
    const bool last = i + 1 == scores.size();
    const double l_recall = static_cast<double>(i + 1) / n;
    const double r_recall = last ? l_recall : static_cast<double>(i + 2) / n;
    if (r_recall - current < current - l_recall && !last) continue;
    out.push_back({scores[i], current});
    current += 1 / (kNumSamplePoints - 1.0);
  }
  if (!out.empty()) out.erase(out.begin());
  return out;
}

// Every pass of evaluate.py's evaluate() for one class over `sequences`, in order.
SamotaSummary run_passes(std::span<const SamotaSequence> sequences) {
  std::vector<SequenceState> states;
  for (const SamotaSequence& s : sequences) states.push_back(initial_state(s));
  PassRunner runner;
  const auto pass = [&](double threshold, bool collect) {
    PassTotals t;
    for (std::size_t i = 0; i < sequences.size(); ++i)
      runner.run(sequences[i], states[i], threshold, collect, t);
    return t;
  };
  const PassTotals first = pass(kNoThreshold, true);
  SamotaSummary out;
  double best_mota = 0, best_threshold = kNoThreshold;
  double smota_sum = 0, mota_sum = 0, motp_sum = 0;
  for (const Threshold& th : recall_thresholds(first.scores, first.tp + first.fn)) {
    SamotaValues v = finalise(pass(th.score, false), th.score, th.recall);
    smota_sum += v.smota, mota_sum += v.mota, motp_sum += v.motp;
    if (v.mota > best_mota) best_threshold = th.score, best_mota = v.mota;
    out.per_recall.push_back(v);
  }
  out.best = finalise(pass(best_threshold, false), best_threshold, 1.0);
  out.samota = smota_sum / (kNumSamplePoints - 1);
  out.amota = mota_sum / (kNumSamplePoints - 1);
  out.amotp = motp_sum / (kNumSamplePoints - 1);
  return out;
}

}  // namespace

Samota keep_samota(const SequenceView& sequence, Category cls, const SamotaSettings& settings) {
  Samota out;
  out.sequences.push_back(SequenceBuilder(cls, settings).build(sequence));
  return out;
}

Samota evaluate_samota(const SequenceView& sequence, Category cls, const SamotaSettings& settings) {
  Samota out = keep_samota(sequence, cls, settings);
  out.summary = run_passes(out.sequences);
  return out;
}

Samota combine_samota(std::span<const Samota> parts) {
  Samota out;
  for (const Samota& p : parts)
    out.sequences.insert(out.sequences.end(), p.sequences.begin(), p.sequences.end());
  out.summary = run_passes(out.sequences);
  return out;
}

Samota average_samota(std::span<const Samota> classes) {
  Samota out;
  if (classes.empty()) return out;
  SamotaSummary& s = out.summary;
  SamotaValues& b = s.best;
  for (const Samota& c : classes) {
    const SamotaSummary& x = c.summary;
    s.samota += x.samota, s.amota += x.amota, s.amotp += x.amotp;
    for (auto [to, from] : {std::pair{&b.mota, x.best.mota},
                            {&b.motp, x.best.motp},
                            {&b.moda, x.best.moda},
                            {&b.smota, x.best.smota},
                            {&b.recall, x.best.recall},
                            {&b.precision, x.best.precision},
                            {&b.f1, x.best.f1},
                            {&b.mt, x.best.mt},
                            {&b.pt, x.best.pt},
                            {&b.ml, x.best.ml}})
      *to += from;
    b.tp += x.best.tp, b.fp += x.best.fp, b.fn += x.best.fn;
    b.id_switches += x.best.id_switches, b.fragments += x.best.fragments;
  }
  const double n = static_cast<double>(classes.size());
  for (double* f : {&s.samota, &s.amota, &s.amotp, &b.mota, &b.motp, &b.moda, &b.smota, &b.recall,
                    &b.precision, &b.f1, &b.mt, &b.pt, &b.ml})
    *f /= n;
  return out;
}

}  // namespace motbench
