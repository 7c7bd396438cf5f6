#pragma once
// score_as_logit: a detection's score in logit units, as the life cycles that weigh evidence
// use it. PointRCNN's scores already are logits; a probability p (SMURF's) is log(p / (1 − p)).

#include <cmath>

namespace motbench {

inline double score_as_logit(double score, bool score_is_probability) {
  return score_is_probability ? std::log(score / (1 - score)) : score;
}

}  // namespace motbench
