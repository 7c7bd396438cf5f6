#pragma once
// GroundTruthFile: the ground truth of one sequence (a KITTI-format `label_02/SEQ.txt`) as
// objects per frame in the tracking frame, and written back in the dataset's convention.

#include <cstddef>
#include <string>
#include <vector>

#include "core/data/kitti_object_file.hpp"
#include "core/data/kitti_tracking_file.hpp"
#include "core/data/sequence.hpp"

namespace motbench {

// Reads `path` for a sequence of `num_frames` frames by the rules of
// core/data/kitti_object_file.hpp, all of them: frames in order and inside the sequence, a
// known type for the convention, a track id >= 0 on every object but DontCare, the one
// track-id rule. Boxes in the tracking frame; an image box of four -1 means "unknown".
PerFrame<GroundTruthObject> read_ground_truth_file(const std::string& path, std::size_t num_frames,
                                                   FileConvention convention);
// The same on a file's `content`, named `path` in errors.
PerFrame<GroundTruthObject> parse_ground_truth(const std::string& path, std::string_view content,
                                               std::size_t num_frames, FileConvention convention);

// The file rows of the ground truth, frame by frame in stored order; View-of-Delft rows carry
// the score column.
std::vector<KittiTrackingRow> ground_truth_rows(const PerFrame<GroundTruthObject>& frames,
                                                FileConvention convention);
std::string format_ground_truth(const PerFrame<GroundTruthObject>& frames,
                                FileConvention convention,
                                NumberFormat format = NumberFormat::Fixed6);

// The image box of a row, or nothing when the file writes -1 -1 -1 -1; and the other way round.
std::optional<ImageBox> known_image_box(const ImageBox& box);
ImageBox image_box_or_unknown(const std::optional<ImageBox>& box);

// How a dataset's own files make objects of checked rows (read_kitti_objects): the box in the
// tracking frame, an image box of four -1 "unknown".
template <class Object>
auto tracking_frame_object(FileConvention convention) {
  return [convention](const KittiTrackingRow& r, Category category) {
    return kitti_object<Object>(r, category, box_of(r, convention), known_image_box(r.image_box));
  };
}

}  // namespace motbench
