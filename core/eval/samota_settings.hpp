#pragma once
// SamotaSettings: the rules and overlap of AB3DMOT's evaluate.py (core/eval/samota.hpp), a part
// of EvalSettings.

#include <optional>
#include <string_view>

namespace motbench {

enum class SamotaDimension { ThreeD, TwoD };  // 3D IoU of the boxes, or 2D IoU of image boxes

struct SamotaSettings {
  SamotaDimension dimension = SamotaDimension::ThreeD;
  double min_overlap = 0.25;  // IoU a pair needs (evaluate.py: 0.25 for 3D, 0.5 for 2D)
  // evaluate.py's fixed KITTI rules.
  int max_truncation = 0, max_occlusion = 2;
  double min_height = 25;  // px; unmatched tracker boxes this tall or less are forgiven
};

// evaluate.py's defaults for a dimension: 0.25 for 3D, 0.5 for 2D.
SamotaSettings default_samota_settings(SamotaDimension dimension);
// "3d" / "2d" (any case); nothing for another name.
std::optional<SamotaDimension> parse_samota_dimension(std::string_view name);

}  // namespace motbench
