#pragma once
// TrackIdCheck: the one duplicate-id rule of every KITTI-format tracking file motbench reads
// (ground truth and tracker output, for datasets and for the evaluator). The rule: a track id
// occurs at most once per frame and class; the same id in one frame for two classes is allowed
// (TrackEval's kitti_2d_box and mots readers check ids per timestep within the class being
// evaluated). Rows with a negative id (KITTI's DontCare regions) and DontCare and Other rows are
// not checked: no class is evaluated on them.

#include <cstddef>
#include <string>
#include <tuple>
#include <vector>

#include "core/data/category.hpp"
#include "core/data/kitti_tracking_file.hpp"

namespace motbench {

// Fed the rows of one file in file order; throws InputError naming the file, the line of the
// duplicate that comes first in the file, field "id", and the line of its first occurrence.
// Rows of one frame usually come together, so each run of one frame is checked when it ends (a
// sort of a few keys, no table of every key); a file whose frames go back is checked as a whole
// at its end.
class TrackIdCheck {
 public:
  explicit TrackIdCheck(std::string path) : path_(std::move(path)) {}
  void add(const KittiTrackingRow& row, Category category);
  // After the last row.
  void finish();

 private:
  struct Key {
    int frame = 0;
    Category category = Category::Other;
    int id = 0;
    std::size_t line = 0;
    auto rank() const { return std::tie(frame, category, id, line); }
    bool same_object(const Key& k) const {
      return frame == k.frame && category == k.category && id == k.id;
    }
  };
  void end_run(int next_frame);
  void check(std::size_t begin);

  std::string path_;
  std::vector<Key> keys_;
  std::size_t run_begin_ = 0;
  int run_frame_ = -1, max_frame_ = -1;
  bool frames_went_back_ = false;
};

}  // namespace motbench
