#pragma once
// Test support for driving a life cycle hook by hook: a frame of a 10 Hz sequence and a
// detection that carries only its score (what life cycles read).

#include "trackers/frame.hpp"

namespace motbench::test {

inline FrameContext frame(int index) {
  return FrameContext{index, 0.1 * index, 0.1, {}, {}};
}

inline Detection scored(double score) {
  Detection d;
  d.score = score;
  return d;
}

}  // namespace motbench::test
