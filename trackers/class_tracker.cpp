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

void ClassTracker::collect_pairs(Similarity& similarity, std::size_t num_detections,
                                 bool all_pairs) {
  pairs_.clear();
  const std::size_t n = track_ptrs_.size();
  const double max_cost = similarity.max_cost();
  if (all_pairs || !c_.gate) {
    for (std::size_t t = 0; t < n; ++t)
      for (std::size_t d = 0; d < num_detections; ++d) {
        const double cost = all_pairs ? similarity.full_cost(t, d) : similarity.cost(t, d);
        if (all_pairs || cost <= max_cost)
          pairs_.push_back({static_cast<int>(t), static_cast<int>(d), cost});
      }
    return;
  }
  // Gate sweep: detections sorted by x; each track looks only at the x window its gate allows.
  detection_order_.resize(num_detections);
  for (std::size_t d = 0; d < num_detections; ++d) detection_order_[d] = static_cast<int>(d);
  const auto& dets = detections_;
  std::sort(detection_order_.begin(), detection_order_.end(), [&](int a, int b) {
    return dets[a].box.x < dets[b].box.x || (dets[a].box.x == dets[b].box.x && a < b);
  });
  double max_detection_gate = 0;
  for (std::size_t d = 0; d < num_detections; ++d)
    max_detection_gate = std::max(max_detection_gate, similarity.detection_gate(d));
  for (std::size_t t = 0; t < n; ++t) {
    const Box& tb = track_ptrs_[t]->box;
    const double tg = similarity.track_gate(t);
    const double reach = tg + max_detection_gate;
    auto first = detection_order_.begin(), last = detection_order_.end();
    if (std::isfinite(reach)) {
      first = std::lower_bound(first, last, tb.x - reach,
                               [&](int d, double x) { return dets[d].box.x < x; });
      last = std::upper_bound(first, last, tb.x + reach,
                              [&](double x, int d) { return x < dets[d].box.x; });
    }
    for (auto it = first; it != last; ++it) {
      const int d = *it;
      const double r = tg + similarity.detection_gate(d);
      const double dx = dets[d].box.x - tb.x, dy = dets[d].box.y - tb.y;
      if (std::isfinite(r) && dx * dx + dy * dy > r * r) continue;
      const double cost = similarity.cost(t, d);
      if (cost <= max_cost) pairs_.push_back({static_cast<int>(t), d, cost});
    }
  }
  std::sort(pairs_.begin(), pairs_.end(), [](const PairCost& a, const PairCost& b) {
    return a.track < b.track || (a.track == b.track && a.detection < b.detection);
  });
}

void ClassTracker::associate(std::span<const int> track_indices,
                             std::span<const Detection> detections, Similarity& similarity,
                             Assigner& assigner) {
  track_ptrs_.clear();
  for (int i : track_indices) track_ptrs_.push_back(&tracks_[i]);
  detections_ = detections;
  matches_.clear();
  if (track_ptrs_.empty() || detections.empty()) return;
  similarity.prepare(track_ptrs_, detections, *c_.prediction);
  collect_pairs(similarity, detections.size(), assigner.needs_all_pairs());
  AssociationProblem problem{track_ptrs_, detections, pairs_, similarity.max_cost()};
  assigner.assign(problem, matches_);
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
