#include "core/data/track_id_check.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "core/io/input_error.hpp"

namespace motbench {

void TrackIdCheck::add(const KittiTrackingRow& r, Category c) {
  if (r.track_id < 0 || c == Category::DontCare || c == Category::Other) return;
  if (r.frame != run_frame_) end_run(r.frame);
  keys_.push_back(Key{r.frame, c, r.track_id, r.line});
}

void TrackIdCheck::finish() {
  end_run(run_frame_);
  if (frames_went_back_) check(0);
}

void TrackIdCheck::end_run(int next_frame) {
  check(run_begin_);
  run_begin_ = keys_.size();
  frames_went_back_ = frames_went_back_ || next_frame < max_frame_;
  max_frame_ = std::max(max_frame_, next_frame);
  run_frame_ = next_frame;
}

// Sorts keys_[begin …] and throws for the duplicate whose second row comes first in the file.
void TrackIdCheck::check(std::size_t begin) {
  const auto first = keys_.begin() + static_cast<std::ptrdiff_t>(begin);
  std::sort(first, keys_.end(), [](const Key& a, const Key& b) { return a.rank() < b.rank(); });
  const Key* earlier = nullptr;
  const Key* later = nullptr;
  // Indices, not `k + 1 < end`: with no keys that would offset a null pointer (UB).
  for (std::size_t i = begin; i + 1 < keys_.size(); ++i)
    if (keys_[i].same_object(keys_[i + 1]) && (!later || keys_[i + 1].line < later->line))
      earlier = &keys_[i], later = &keys_[i + 1];
  if (later)
    throw InputError(
        path_, std::to_string(later->line), "id",
        fmt::format("id {} occurs twice in frame {} for class {} (first on line {})", later->id,
                    later->frame, category_name(later->category), earlier->line));
}

}  // namespace motbench
