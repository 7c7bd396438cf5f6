#include "cli/evaluation_options.hpp"

#include <fmt/format.h>

#include "cli/commands.hpp"

namespace motbench::cli {

void add_evaluation_options(CLI::App& cmd, EvaluationOptions& o) {
  cmd.add_option("--protocol", o.protocol,
                 "kitti (TrackEval's KITTI rules: DontCare, distractors, occlusion/truncation, "
                 "25 px height) or vod (View-of-Delft radar convention: no distractors, "
                 "occlusion <= 2, no height rule). Default: the dataset's, else kitti");
  cmd.add_option("--sim,--similarity", o.similarity,
                 "Similarity: 2d-iou (kitti default), bev-iou, 3d-iou, center-dist (vod default: "
                 "max(0, 1 - d / d0) on the BEV centre distance)");
  cmd.add_option("--d0,--zero-distance", o.zero_distance,
                 "Zero distance of center-dist in metres (kitti 2, vod 4)");
  cmd.add_option("--min-height", o.min_height,
                 "Unmatched tracker boxes this many px tall or less are removed (kitti 25; -1 "
                 "disables the rule, for 3D-only trackers)");
  cmd.add_option("--samota-dim", o.samota_dimension,
                 "AB3DMOT's sAMOTA (with --metrics ...,samota or --metric sAMOTA): 3d (3D box "
                 "IoU, the default) or 2d (image box IoU)");
  cmd.add_option("--samota-iou", o.samota_iou,
                 "IoU a pair needs for sAMOTA, in (0, 1] (default 0.25 for 3d, 0.5 for 2d; "
                 "AB3DMOT also reports 0.5 and 0.7)");
}

EvalSettings evaluation_settings(const EvaluationOptions& o, const std::string& default_protocol) {
  const std::string name = o.protocol.empty() ? default_protocol : o.protocol;
  const std::optional<Protocol> protocol = find_protocol(name);
  if (!protocol)
    throw UsageError(fmt::format("--protocol: unknown protocol '{}' (kitti, vod)", name));
  EvalSettings s = default_settings(*protocol);
  if (!o.similarity.empty()) {
    const std::optional<SimilarityKind> kind = parse_similarity(o.similarity);
    if (!kind)
      throw UsageError(fmt::format(
          "--sim: unknown similarity '{}' (2d-iou, bev-iou, 3d-iou, center-dist)", o.similarity));
    s.similarity.kind = *kind;
  }
  if (o.zero_distance) {
    if (!(*o.zero_distance > 0)) throw UsageError("--d0 must be a positive distance in metres");
    s.similarity.zero_distance = *o.zero_distance;
  }
  if (o.min_height) s.min_height = *o.min_height;
  if (!o.samota_dimension.empty()) {
    const std::optional<SamotaDimension> dim = parse_samota_dimension(o.samota_dimension);
    if (!dim)
      throw UsageError(
          fmt::format("--samota-dim: unknown dimension '{}' (3d, 2d)", o.samota_dimension));
    s.samota = default_samota_settings(*dim);
  }
  if (o.samota_iou) {
    if (!(*o.samota_iou > 0 && *o.samota_iou <= 1))
      throw UsageError(fmt::format("--samota-iou: {} is outside (0, 1]", *o.samota_iou));
    s.samota.min_overlap = *o.samota_iou;
  }
  return s;
}

}  // namespace motbench::cli
