#include "core/data/kitti_object_file.hpp"

#include <fmt/format.h>

#include "core/data/frame_order.hpp"
#include "core/data/track_id_check.hpp"
#include "core/io/input_error.hpp"

namespace motbench {

namespace {

KittiTrackingReadOptions row_options(const KittiObjectRules& rules) {
  KittiTrackingReadOptions o;
  o.require_score = rules.require_score;
  o.require_sorted_frames = rules.ascending_frames;
  o.allow_nonpositive_size = rules.allow_nonpositive_size;
  o.allow_radar = rules.radar_columns;
  return o;
}

// The rules' checks on rows the row reader has checked already, in file order.
class ObjectChecks {
 public:
  ObjectChecks(const std::string& path, const KittiObjectRules& rules,
               const KittiObjectVisitor& row)
      : path_(path), rules_(rules), row_(row), ids_(path) {}

  void operator()(const KittiTrackingRow& r) {
    if (rules_.num_frames && static_cast<std::size_t>(r.frame) >= *rules_.num_frames)
      fail(r, "frame", *frame_order_problem(r.frame, -1, *rules_.num_frames));
    const std::optional<Category> category = parse_type(r.type, rules_.convention);
    if (!category) fail(r, "type", unknown_type(r.type));
    if (rules_.ids_nonnegative && r.track_id < 0 && *category != Category::DontCare)
      fail(r, "id", fmt::format("track id {} is negative on a '{}' object", r.track_id, r.type));
    if (rules_.check_ids) ids_.add(r, *category);
    row_(r, *category);
  }
  void finish() {
    if (rules_.check_ids) ids_.finish();
  }

 private:
  // A KITTI type name in a file read by another convention is most likely a folder that
  // `motbench simulate --from` wrote (KITTI names, the source's protocol): say how to read it.
  std::string unknown_type(const std::string& type) const {
    std::string what = fmt::format("unknown class '{}' for the {} convention", type,
                                   convention_name(rules_.convention));
    if (rules_.convention != FileConvention::KittiCamera &&
        parse_type(type, FileConvention::KittiCamera))
      what += fmt::format(
          " (a KITTI type name: a folder in KITTI layout, as motbench simulate writes, is read "
          "in its own convention with --dataset FOLDER)");
    return what;
  }

  [[noreturn]] void fail(const KittiTrackingRow& r, const char* field, const std::string& what) {
    throw InputError(path_, std::to_string(r.line), field, what);
  }

  const std::string& path_;
  const KittiObjectRules& rules_;
  const KittiObjectVisitor& row_;
  TrackIdCheck ids_;
};

}  // namespace

void for_each_kitti_object(const std::string& path, const KittiObjectRules& rules,
                           const KittiObjectVisitor& row, std::optional<std::string_view> content) {
  ObjectChecks checks(path, rules, row);
  if (content)
    parse_each_kitti_tracking_row(path, *content, row_options(rules), std::ref(checks));
  else
    read_each_kitti_tracking_row(path, row_options(rules), std::ref(checks));
  checks.finish();
}

}  // namespace motbench
