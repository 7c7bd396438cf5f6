#pragma once
// A pipeline catalogue of three combinations that differ only in the similarity: 3D IoU, BEV IoU
// (overlaps with thresholds kept above 0, so a pair that does not overlap is never admissible)
// or the 3D centre distance, each with its threshold tunable. A track left unmatched ends
// (max_age 1), so no coasted box is reported. Small enough for whole studies under the
// sanitizers (vod-smurf's catalogue holds 1,575 combinations).

#include <string>

namespace motbench::test {

inline std::string similarity_catalogue_json() {
  return R"({
    "fixed": {"gate": true, "ego_motion": false},
    "stages": {
      "preprocessing": [{"name": "none", "set": {}}],
      "prediction": [{"name": "zero_velocity", "set": {"prediction": {"type": "detection_velocity", "velocity": "zero"}}}],
      "similarity": [
        {"name": "iou_3d", "set": {"similarity": {"type": "iou_3d", "threshold": 0.01}},
         "parameters": [{"name": "iou_threshold", "path": "/similarity/threshold", "type": "real", "bounds": [0.01, 0.5]}]},
        {"name": "bev_iou", "set": {"similarity": {"type": "bev_iou", "threshold": 0.01}},
         "parameters": [{"name": "iou_threshold", "path": "/similarity/threshold", "type": "real", "bounds": [0.01, 0.5]}]},
        {"name": "center_distance_3d", "set": {"similarity": {"type": "center_distance_3d", "threshold": 2}},
         "parameters": [{"name": "max_distance", "path": "/similarity/threshold", "type": "real", "bounds": [0.3, 5]}]}
      ],
      "association": [{"name": "hungarian", "set": {"association": {"type": "hungarian"}}}],
      "life": [{"name": "count", "set": {"life": {"type": "count", "min_hits": 1, "max_age": 1}}}],
      "report": [{"name": "every_row", "set": {}}]
    }
  })";
}

}  // namespace motbench::test
