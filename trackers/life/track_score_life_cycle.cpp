#include "trackers/life/track_score_life_cycle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "trackers/life/score_logit.hpp"

namespace motbench {

TrackScoreLifeCycle::TrackScoreLifeCycle(const TrackScoreLifeCycleParams& p)
    : p_(p),
      log_hit_(std::log(p.detection_probability)),
      log_miss_(std::log(1 - p.detection_probability)) {}

double TrackScoreLifeCycle::hit_gain(const Detection& detection) const {
  // A probability of 1 (or 0) would make the evidence infinite.
  const double score =
      p_.score_is_probability ? std::clamp(detection.score, 1e-6, 1 - 1e-6) : detection.score;
  return log_hit_ + p_.score_weight * score_as_logit(score, p_.score_is_probability) +
         p_.score_offset;
}

void TrackScoreLifeCycle::add(Track& track, double gain) const {
  track.life_score += gain;
  track.life_peak = std::max(track.life_peak, track.life_score);
  if (track.life_score >= p_.confirm_score) track.life_state = Confirmed;
}

void TrackScoreLifeCycle::on_birth(Track& track, const Detection& detection,
                                   const FrameContext& frame) const {
  LifeCycle::on_birth(track, detection, frame);
  track.life_state = Tentative;
  track.life_score = 0;
  track.life_peak = std::numeric_limits<double>::lowest();
  add(track, hit_gain(detection));
}

void TrackScoreLifeCycle::on_matched(Track& track, const Detection& detection,
                                     const FrameContext& frame) const {
  LifeCycle::on_matched(track, detection, frame);
  add(track, hit_gain(detection));
}

void TrackScoreLifeCycle::on_missed(Track& track, const FrameContext& frame) const {
  LifeCycle::on_missed(track, frame);
  add(track, log_miss_);
}

bool TrackScoreLifeCycle::is_dead(const Track& track, const FrameContext&) const {
  return track.life_score < track.life_peak - p_.drop_score;
}

bool TrackScoreLifeCycle::report(const Track& track, const FrameContext& frame,
                                 TrackedObject& out) const {
  if (track.life_state != Confirmed || is_dead(track, frame)) return false;
  if (!track.matched && !p_.report_coasted) return false;
  out = report_from_track(track);
  return true;
}

std::unique_ptr<LifeCycle> make_track_score_life_cycle(const ConfigNode& node) {
  TrackScoreLifeCycleParams p;
  p.detection_probability =
      node.number("detection_probability", p.detection_probability, 1e-6, 1 - 1e-6);
  p.score_weight = node.number("score_weight", p.score_weight, 0, 1e6);
  p.score_offset = node.number("score_offset", p.score_offset, -1e6, 1e6);
  p.confirm_score = node.number("confirm_score", p.confirm_score, -1e6, 1e6);
  p.drop_score = node.number("drop_score", p.drop_score, 1e-9, 1e6);
  p.score_is_probability = node.boolean("score_is_probability", p.score_is_probability);
  p.report_coasted = node.boolean("report_coasted", p.report_coasted);
  return std::make_unique<TrackScoreLifeCycle>(p);
}

}  // namespace motbench
