#pragma once
// KittiObjectFile: the one reading of a KITTI-format tracking file (ground truth or tracker
// output; for datasets, for trackers run as programs and for the evaluator) into objects per
// frame. Every reader applies the same rules beyond the row checks of read_kitti_tracking_file:
//  - a frame lies inside the sequence (0 … num_frames-1) when its length is known, and frames
//    never decrease when `ascending_frames` (motbench's dataset files; TrackEval reads any order);
//  - the type is a class name of the file's convention (parse_type);
//  - with `ids_nonnegative`, only DontCare rows carry a negative track id (KITTI's -1 regions);
//  - with `check_ids`, the one track-id rule of core/data/track_id_check.hpp.
// Readers differ only in the object they make of a checked row (which box, which fields).

#include <cstddef>
#include <functional>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/data/kitti_tracking_file.hpp"
#include "core/data/sequence.hpp"

namespace motbench {

struct KittiObjectRules {
  FileConvention convention = FileConvention::KittiCamera;
  std::optional<std::size_t> num_frames;  // without: the sequence ends at the last frame seen
  bool ascending_frames = false;
  bool require_score = false;          // results files: the 18th column
  bool allow_nonpositive_size = true;  // DontCare rows carry -1 placeholder sizes
  bool ids_nonnegative = false;
  bool check_ids = true;
  bool radar_columns = false;  // detections files: optional radar columns after the score
};

// Checks each row of the file at `path` (or of `content`, named `path` in errors) by `rules`
// and hands it to `row` with its class, in file order. Throws InputError naming file, line and
// field.
using KittiObjectVisitor = std::function<void(const KittiTrackingRow&, Category)>;
void for_each_kitti_object(const std::string& path, const KittiObjectRules& rules,
                           const KittiObjectVisitor& row,
                           std::optional<std::string_view> content = std::nullopt);

// Sorts objects into frames. A file's rows of one frame usually come together, so they are
// gathered in one scratch vector and moved into their frame at its exact size: growing each
// frame's vector row by row would allocate and move several times per frame.
template <class T>
class FrameCollector {
 public:
  explicit FrameCollector(std::optional<std::size_t> num_frames) {
    if (num_frames) frames_.resize(*num_frames);
  }
  void add(int frame, T object) {
    if (frame != frame_) flush();
    frame_ = frame;
    pending_.push_back(std::move(object));
  }
  PerFrame<T> finish() {
    flush();
    return std::move(frames_);
  }

 private:
  void flush() {
    if (pending_.empty()) return;
    const auto f = static_cast<std::size_t>(frame_);
    if (f >= frames_.size()) frames_.resize(f + 1);
    std::vector<T>& out = frames_[f];
    if (out.empty()) out.reserve(pending_.size());  // else a frame seen again: let it grow
    std::move(pending_.begin(), pending_.end(), std::back_inserter(out));
    pending_.clear();
  }

  PerFrame<T> frames_;
  std::vector<T> pending_;
  int frame_ = -1;
};

// The object of a checked row with the box and image box its reader chose: class, box, image
// box, alpha, score (1 when the file has none) and, where the type has them, the track id, the
// type name, truncation and occlusion.
template <class Object>
Object kitti_object(const KittiTrackingRow& r, Category category, const Box& box,
                    const std::optional<ImageBox>& image_box) {
  Object o;
  o.category = category;
  o.box = box;
  o.image_box = image_box;
  o.alpha = r.alpha;
  o.score = r.score.value_or(1.0);
  if constexpr (requires { o.track_id; }) o.track_id = r.track_id;
  if constexpr (requires { o.radar; }) o.radar = r.radar;
  if constexpr (requires { o.truncation; }) {
    o.type = r.type;
    o.truncation = r.truncation;
    o.occlusion = r.occlusion;
  }
  return o;
}

// The objects `make(row, category)` builds of every checked row, per frame; with a known
// `num_frames`, exactly that many frames. The rows are the file's at `path`, or `content` named
// `path` in errors.
template <class Object, class Make>
PerFrame<Object> read_kitti_objects(const std::string& path, const KittiObjectRules& rules,
                                    Make make,
                                    std::optional<std::string_view> content = std::nullopt) {
  FrameCollector<Object> frames(rules.num_frames);
  for_each_kitti_object(
      path, rules, [&](const KittiTrackingRow& r, Category c) { frames.add(r.frame, make(r, c)); },
      content);
  return frames.finish();
}

}  // namespace motbench
