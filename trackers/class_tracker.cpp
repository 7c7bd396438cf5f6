#include "trackers/class_tracker.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/geometry/image_projection.hpp"
#include "core/io/input_error.hpp"

namespace motbench {

bool ReportRule::passes(const Track& track) const {
  if (score == Score::Detection) return track.detection.score >= min_score;
  return track.scored_hits > 0 && track.score_sum / track.scored_hits >= min_score;
}

bool ReportRule::projects_image_box(const Track& track) const {
  return image_box == ImageBox::Projected ||
         (image_box == ImageBox::ProjectedWhenMissed && !track.matched);
}

namespace {

ImageBox projected_image_box(const FrameContext& context, const Box& box) {
  if (!context.calibration)
    throw InputError("", "", "image_box",
                     "a projected image box (\"report\": {\"image_box\": ...}) needs the "
                     "sequence's KITTI calibration");
  return project_to_image(context.calibration->p2, to_kitti_camera(box));
}

}  // namespace

ClassTracker::ClassTracker(Category category, PipelineComponents components)
    : category_(category), c_(std::move(components)) {
  if (!c_.prediction || !c_.similarity || !c_.association || !c_.life)
    throw std::invalid_argument(
        "ClassTracker: prediction, similarity, association and life are required");
  if (!c_.secondary_similarity != !c_.secondary_association)
    throw std::invalid_argument("ClassTracker: secondary similarity and association go together");
}

void ClassTracker::associate(std::span<const int> track_indices,
                             std::span<const Detection> detections, Similarity& similarity,
                             Assigner& assigner) {
  track_ptrs_.clear();
  for (int i : track_indices) track_ptrs_.push_back(&tracks_[i]);
  matches_.clear();
  if (track_ptrs_.empty() || detections.empty()) return;
  similarity.prepare(track_ptrs_, detections, *c_.prediction);
  if (c_.gate && detections.size() >= kCheapestPairsFrom && assigner.takes_cheapest_first() &&
      !assigner.needs_all_pairs() &&
      candidates_.can_collect_cheapest(similarity, track_ptrs_, detections)) {
    associate_on_cheapest_pairs(detections, similarity, assigner);
    return;
  }
  candidates_.collect(similarity, track_ptrs_, detections, c_.gate, assigner.needs_all_pairs(),
                      pairs_);
  assigner.assign({track_ptrs_, detections, pairs_, similarity.max_cost()}, matches_);
}

// Each track starts with its few cheapest pairs; a track whose list was cut and that went
// unmatched gets four times as many, until the greedy leaves no such track
// (trackers/similarity/candidate_pairs.hpp says why the result is then the greedy's on all pairs).
void ClassTracker::associate_on_cheapest_pairs(std::span<const Detection> detections,
                                               Similarity& similarity, Assigner& assigner) {
  const std::size_t n = track_ptrs_.size();
  wanted_.assign(n, kFirstCheapestPairs);
  pairs_.clear();
  candidates_.index(detections);
  candidates_.collect_cheapest(similarity, track_ptrs_, wanted_, pairs_, cut_);
  for (;;) {
    assigner.assign({track_ptrs_, detections, pairs_, similarity.max_cost()}, matches_);
    matched_.assign(n, 0);
    for (const Match& m : matches_) matched_[m.track] = 1;
    widened_.assign(n, 0);
    bool any = false;
    for (std::size_t t = 0; t < n; ++t)
      if (cut_[t] && !matched_[t]) {
        wanted_[t] *= 4;
        widened_[t] = wanted_[t];
        any = true;
      }
    if (!any) return;
    // A matched track keeps its list (and its cut mark: a later round may leave it unmatched).
    std::erase_if(pairs_, [&](const PairCost& p) { return widened_[p.track] > 0; });
    candidates_.collect_cheapest(similarity, track_ptrs_, widened_, pairs_, recut_);
    for (std::size_t t = 0; t < n; ++t)
      if (widened_[t] > 0) cut_[t] = recut_[t];
  }
}

void ClassTracker::step(const FrameContext& context, FrameDetections& frame, IdSource& ids,
                        std::vector<TrackedObject>& out) {
  if (c_.frame) {
    c_.frame->to_tracking(context, frame.detections);
    c_.frame->to_tracking(context, frame.low_score);
  }
  for (const auto& p : c_.preprocessing) p->apply(frame);
  const MotionModel& motion = *c_.prediction;
  const LifeCycle& life = *c_.life;
  if (frame.detections.empty() && life.empty_frame_ends_tracks()) {
    tracks_.clear();
    return;
  }

  for (Track& t : tracks_) {
    motion.predict(t, context.dt);
    life.on_predicted(t, context);
  }
  if (c_.ego_motion && context.ego_pose && context.previous_ego_pose) {
    const Eigen::Matrix4d current_from_previous =
        context.ego_pose->inverse() * *context.previous_ego_pose;
    for (Track& t : tracks_) motion.transform(t, current_from_previous);
  }

  // Main association over every track.
  const std::size_t num_tracks = tracks_.size();
  all_tracks_.resize(num_tracks);
  for (std::size_t i = 0; i < num_tracks; ++i) all_tracks_[i] = static_cast<int>(i);
  track_matched_.assign(num_tracks, 0);
  detection_matched_.assign(frame.detections.size(), 0);
  associate(all_tracks_, frame.detections, *c_.similarity, *c_.association);
  for (const Match& m : matches_) {
    Track& t = tracks_[all_tracks_[m.track]];
    motion.update(t, frame.detections[m.detection]);
    life.on_matched(t, frame.detections[m.detection], context);
    t.score_sum += frame.detections[m.detection].score;
    ++t.scored_hits;
    track_matched_[all_tracks_[m.track]] = 1;
    detection_matched_[m.detection] = 1;
  }

  // Secondary association of the tracks left over against the low-score detections.
  if (c_.secondary_similarity && !frame.low_score.empty()) {
    unmatched_tracks_.clear();
    for (std::size_t i = 0; i < num_tracks; ++i)
      if (!track_matched_[i]) unmatched_tracks_.push_back(static_cast<int>(i));
    associate(unmatched_tracks_, frame.low_score, *c_.secondary_similarity,
              *c_.secondary_association);
    for (const Match& m : matches_) {
      Track& t = tracks_[unmatched_tracks_[m.track]];
      motion.confirm_prediction(t);
      life.on_secondary_match(t, frame.low_score[m.detection], context);
      track_matched_[unmatched_tracks_[m.track]] = 1;
    }
  }
  for (std::size_t i = 0; i < num_tracks; ++i)
    if (!track_matched_[i]) life.on_missed(tracks_[i], context);

  // Births, in detection order.
  for (std::size_t d = 0; d < frame.detections.size(); ++d) {
    if (detection_matched_[d]) continue;
    if (!life.accepts_birth(frame.detections[d])) {
      if (life.unmatched_detections_take_ids()) ids.next();
      continue;
    }
    Track& t = tracks_.emplace_back();
    t.id = ids.next();
    t.category = category_;
    motion.init(t, frame.detections[d]);
    life.on_birth(t, frame.detections[d], context);
    t.score_sum = frame.detections[d].score;
    t.scored_hits = 1;
  }

  TrackedObject object;
  const std::size_t first_reported = out.size();
  for (const Track& t : tracks_)
    if (life.report(t, context, object) && c_.report.passes(t)) {
      if (c_.report.projects_image_box(t))
        object.image_box = projected_image_box(context, object.box);
      out.push_back(object);
    }
  if (c_.frame) c_.frame->from_tracking(context, std::span(out).subspan(first_reported));
  std::erase_if(tracks_, [&](const Track& t) { return life.is_dead(t, context); });
}

}  // namespace motbench
