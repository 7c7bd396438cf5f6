#pragma once
// TrackScoreLifeCycle: the radar trackers' sequential test on a track's log-likelihood ratio
// (target vs. false alarm; Blackman & Popoli, Design and Analysis of Modern Tracking Systems,
// 1999, 6.2). Evidence adds up: strong detections confirm a track in one frame, weak ones need
// several, and how many misses a track survives follows from P_D instead of a fixed max_age.
//   score   L = Σ hits (log P_D + score_weight · ℓ(d) + score_offset) + Σ misses log(1 − P_D),
//           the birth detection counting as a hit; ℓ(d) is the detection's score as a logit
//           (PointRCNN scores are logits; with score_is_probability, log(p / (1 − p)) of the
//           score clamped to [1e-6, 1 − 1e-6], e.g. SMURF's)
//   confirm once L >= confirm_score (for good: Track::life_state 1)
//   death   when L < its peak so far − drop_score (the usual deletion rule)
//   report  confirmed tracks in frames they are matched in the main association; with
//           report_coasted, also while they coast. A secondary match counts as a miss.
//
// Configuration (life type "track_score"): detection_probability (default 0.9, in (0, 1)),
// score_weight (1, >= 0), score_offset (0), confirm_score (3), drop_score (5, > 0),
// score_is_probability (false), report_coasted (false).

#include <memory>

#include "trackers/config/config_node.hpp"
#include "trackers/life/life_cycle.hpp"

namespace motbench {

struct TrackScoreLifeCycleParams {
  double detection_probability = 0.9;
  double score_weight = 1;
  double score_offset = 0;
  double confirm_score = 3;
  double drop_score = 5;
  bool score_is_probability = false;
  bool report_coasted = false;
};

class TrackScoreLifeCycle : public LifeCycle {
 public:
  // Values of Track::life_state.
  enum Phase : int { Tentative = 0, Confirmed = 1 };

  explicit TrackScoreLifeCycle(const TrackScoreLifeCycleParams& p);

  void on_birth(Track& track, const Detection& detection, const FrameContext& frame) const override;
  void on_matched(Track& track, const Detection& detection,
                  const FrameContext& frame) const override;
  void on_missed(Track& track, const FrameContext& frame) const override;
  bool is_dead(const Track& track, const FrameContext& frame) const override;
  bool report(const Track& track, const FrameContext& frame, TrackedObject& out) const override;

  // The score a hit with `detection` adds.
  double hit_gain(const Detection& detection) const;
  const TrackScoreLifeCycleParams& params() const { return p_; }

 private:
  void add(Track& track, double gain) const;

  TrackScoreLifeCycleParams p_;
  double log_hit_, log_miss_;  // log P_D and log(1 − P_D), once
};

std::unique_ptr<LifeCycle> make_track_score_life_cycle(const ConfigNode& node);

}  // namespace motbench
