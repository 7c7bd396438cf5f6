#pragma once
// ClassTracker: the five-stage pipeline for one class — pre-processing, prediction, similarity,
// assignment, life cycle — holding that class's tracks from frame to frame.

#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "trackers/association/assigner.hpp"
#include "trackers/frame.hpp"
#include "trackers/id_source.hpp"
#include "trackers/life/life_cycle.hpp"
#include "trackers/prediction/motion_model.hpp"
#include "trackers/preprocessing/preprocessor.hpp"
#include "trackers/similarity/candidate_pairs.hpp"
#include "trackers/similarity/similarity.hpp"
#include "trackers/track.hpp"
#include "trackers/tracking_frame.hpp"

namespace motbench {

// Which of the tracks the life cycle reports are written: a row only when its score is at least
// `min_score`, the score being the matched detection's (the row's own score column) or the
// track's running mean over its matched detections so far. Online: nothing from later frames.
//
// `image_box` is the 2D box a row carries: the last matched detection's (as AB3DMOT; stale on
// every frame a track coasts), the projection of the row's 3D box by the sequence's camera (as
// CasTrack), or that projection only on the rows of tracks missed this frame.
struct ReportRule {
  enum class Score { Detection, TrackMean };
  enum class ImageBox { Detection, Projected, ProjectedWhenMissed };
  double min_score = -std::numeric_limits<double>::infinity();
  Score score = Score::Detection;
  ImageBox image_box = ImageBox::Detection;

  bool passes(const Track& track) const;
  bool projects_image_box(const Track& track) const;
};

// AB3DMOT's track-confidence post-processing: after the whole sequence, every row of a track
// whose reported rows have a mean score below `min_mean_score` is dropped. Non-causal (it looks
// at later frames), so a configuration holding one is "offline".
struct OfflineTrackFilter {
  double min_mean_score = -std::numeric_limits<double>::infinity();
};

// The components of one class's pipeline.
struct PipelineComponents {
  std::vector<std::unique_ptr<Preprocessor>> preprocessing;  // applied in order
  std::unique_ptr<MotionModel> prediction;
  std::unique_ptr<Similarity> similarity;
  std::unique_ptr<Assigner> association;
  std::unique_ptr<LifeCycle> life;
  // Optional secondary association of the tracks left unmatched against the low-score
  // detections (SimpleTrack's two-stage association); both set or both empty.
  std::unique_ptr<Similarity> secondary_similarity;
  std::unique_ptr<Assigner> secondary_association;
  // Optional change of frame around the pipeline (null: the dataset's tracking frame).
  std::unique_ptr<TrackingFrame> frame;

  ReportRule report;
  std::optional<OfflineTrackFilter> offline_filter;

  bool gate = true;         // false computes every pair's cost (same results, slower)
  bool ego_motion = false;  // compensate ego motion when the frame has poses
};

class ClassTracker {
 public:
  ClassTracker(Category category, PipelineComponents components);

  // One frame of this class: edits `frame` (pre-processing), advances the tracks and appends
  // the reported objects to `out`. New tracks take their ids from `ids`.
  void step(const FrameContext& context, FrameDetections& frame, IdSource& ids,
            std::vector<TrackedObject>& out);
  // Forgets every track (start of a new sequence).
  void reset() { tracks_.clear(); }

  Category category() const { return category_; }
  std::span<const Track> tracks() const { return tracks_; }
  const PipelineComponents& components() const { return c_; }

 private:
  // Matches `track_indices` against `detections` with the given stage; fills matches_ with
  // indices into track_indices / detections.
  void associate(std::span<const int> track_indices, std::span<const Detection> detections,
                 Similarity& similarity, Assigner& assigner);
  void associate_on_cheapest_pairs(std::span<const Detection> detections, Similarity& similarity,
                                   Assigner& assigner);

  // From this many detections, an assigner that takes the cheapest pairs first (global greedy)
  // gets each track's cheapest pairs only: the grid costs more than it saves on smaller frames.
  static constexpr std::size_t kCheapestPairsFrom = 64;
  static constexpr int kFirstCheapestPairs = 4;

  Category category_;
  PipelineComponents c_;
  std::vector<Track> tracks_;

  // Work buffers, kept warm between frames.
  std::vector<const Track*> track_ptrs_;
  std::vector<PairCost> pairs_;
  std::vector<Match> matches_;
  CandidatePairs candidates_;
  std::vector<int> wanted_, widened_;        // per track: cheapest pairs wanted, and re-searched
  std::vector<char> cut_, recut_, matched_;  // per track: its list was cut; matched
  std::vector<int> all_tracks_, unmatched_tracks_;
  std::vector<char> detection_matched_, track_matched_;
};

}  // namespace motbench
