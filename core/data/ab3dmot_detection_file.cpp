#include "core/data/ab3dmot_detection_file.hpp"

#include <fmt/format.h>

#include "core/data/frame_order.hpp"
#include "core/geometry/frames.hpp"
#include "core/io/text_file.hpp"
#include "core/io/text_table.hpp"

namespace motbench {

namespace {

constexpr std::string_view kColumns[] = {"frame", "type",  "x1", "y1",         "x2",
                                         "y2",    "score", "h",  "w",          "l",
                                         "x",     "y",     "z",  "rotation_y", "alpha"};

Category category_of_code(const TextTable& t) {
  switch (t.integer(1, "type")) {
    case 1:
      return Category::Pedestrian;
    case 2:
      return Category::Car;
    case 3:
      return Category::Cyclist;
    default:
      t.fail("type",
             fmt::format("unknown class code '{}' (expected 1 Pedestrian, 2 Car, 3 Cyclist)",
                         t.text(1)));
  }
}

double positive_size(const TextTable& t, std::size_t col, std::string_view name) {
  const double v = t.number(col, name);
  if (!(v > 0)) t.fail(name, fmt::format("box size {} is not positive", v));
  return v;
}

}  // namespace

PerFrame<Detection> parse_ab3dmot_detections(const std::string& path, std::string_view content,
                                             std::size_t num_frames) {
  PerFrame<Detection> frames(num_frames);
  TextTable t(path, content, ',');
  long previous = -1;
  while (t.next()) {
    t.expect_columns(15, 15, kColumns);
    const long frame = t.integer(0, "frame");
    if (auto problem = frame_order_problem(frame, previous, num_frames)) t.fail("frame", *problem);
    previous = frame;
    Detection d;
    d.category = category_of_code(t);
    d.image_box =
        ImageBox{t.number(2, "x1"), t.number(3, "y1"), t.number(4, "x2"), t.number(5, "y2")};
    d.score = t.number(6, "score");
    const KittiCameraBox k{positive_size(t, 7, "h"),  positive_size(t, 8, "w"),
                           positive_size(t, 9, "l"),  t.number(10, "x"),
                           t.number(11, "y"),         t.number(12, "z"),
                           t.number(13, "rotation_y")};
    d.box = from_kitti_camera(k);
    d.alpha = t.number(14, "alpha");
    frames[static_cast<std::size_t>(frame)].push_back(d);
  }
  return frames;
}

PerFrame<Detection> read_ab3dmot_detection_file(const std::string& path, std::size_t num_frames) {
  return parse_ab3dmot_detections(path, read_text_file(path), num_frames);
}

void append_detections(PerFrame<Detection>& into, PerFrame<Detection>&& from) {
  if (into.size() < from.size()) into.resize(from.size());
  for (std::size_t f = 0; f < from.size(); ++f)
    into[f].insert(into[f].end(), std::make_move_iterator(from[f].begin()),
                   std::make_move_iterator(from[f].end()));
}

}  // namespace motbench
