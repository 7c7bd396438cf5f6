#include "trackers/life/confidence_life_cycle.hpp"

#include <cmath>
#include <limits>

#include "trackers/life/score_logit.hpp"

namespace motbench {

void ConfidenceLifeCycle::on_birth(Track& track, const Detection& detection,
                                   const FrameContext& frame) const {
  LifeCycle::on_birth(track, detection, frame);
  track.confidence = PredictionConfidenceRules::kInitial;
}

void ConfidenceLifeCycle::on_predicted(Track& track, const FrameContext& frame) const {
  // time_since_update is still the count before this prediction: 0 after an update or birth.
  track.confidence = p_.confidence.predicted(track.confidence, track.time_since_update);
  LifeCycle::on_predicted(track, frame);
}

void ConfidenceLifeCycle::on_matched(Track& track, const Detection& detection,
                                     const FrameContext& frame) const {
  const double score = p_.float32_scores ? static_cast<double>(static_cast<float>(detection.score))
                                         : detection.score;
  // σ(logit(p)) = p: a probability enters the gain as it is.
  const double logit = score_as_logit(score, p_.score_is_probability);
  track.confidence = p_.confidence.updated(track.confidence, track.time_since_update, logit);
  LifeCycle::on_matched(track, detection, frame);
}

bool ConfidenceLifeCycle::is_dead(const Track& track, const FrameContext&) const {
  if (track.time_since_update >= p_.max_prediction_num) return true;
  const bool never_updated_after_birth = track.hits == 1 && track.time_since_update == track.age;
  return never_updated_after_birth && track.age + 1 >= p_.max_prediction_num_for_new_object;
}

bool ConfidenceLifeCycle::report(const Track& track, const FrameContext&,
                                 TrackedObject& out) const {
  if (!track.matched || track.detection.score < p_.post_score) return false;
  out = report_from_track(track);
  return true;
}

std::unique_ptr<LifeCycle> make_confidence_life_cycle(const ConfigNode& node) {
  constexpr double kBig = std::numeric_limits<double>::max();
  ConfidenceLifeCycleParams p;
  p.init_score = node.number("init_score", p.init_score, -kBig, kBig);
  p.post_score = node.number("post_score", p.post_score, -kBig, kBig);
  p.max_prediction_num = node.integer("max_prediction_num", p.max_prediction_num, 1, 1000000);
  p.max_prediction_num_for_new_object = node.integer(
      "max_prediction_num_for_new_object", p.max_prediction_num_for_new_object, 1, 1000000);
  p.confidence.decay = node.number("prediction_score_decay", p.confidence.decay, 0, 1);
  p.confidence.decay_after_update =
      node.number("decay_after_update", p.confidence.decay_after_update, 0, kBig);
  p.confidence.gain_after_update =
      node.number("gain_after_update", p.confidence.gain_after_update, 0, kBig);
  if (p.confidence.decay * p.confidence.decay_after_update > 1)
    node.fail("decay_after_update", "prediction_score_decay × decay_after_update must be <= 1");
  p.float32_scores = node.boolean("float32_scores", p.float32_scores);
  p.sparse_ids = node.boolean("sparse_ids", p.sparse_ids);
  p.score_is_probability = node.boolean("score_is_probability", p.score_is_probability);
  return std::make_unique<ConfidenceLifeCycle>(p);
}

}  // namespace motbench
