#include "core/data/ego_pose_file.hpp"

#include <fmt/format.h>

#include "core/io/text_file.hpp"
#include "core/io/text_table.hpp"

namespace motbench {

std::vector<Eigen::Matrix4d> parse_ego_poses(const std::string& path, std::string_view content,
                                             std::size_t num_frames) {
  std::vector<Eigen::Matrix4d> poses;
  TextTable t(path, content, ' ');
  while (t.next()) {
    if (t.columns() != 12 && t.columns() != 16)
      t.fail("pose", fmt::format("expected 12 or 16 numbers, found {}", t.columns()));
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    const int rows = t.columns() == 12 ? 3 : 4;
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < 4; ++c)
        m(r, c) = t.number(static_cast<std::size_t>(r * 4 + c), fmt::format("pose[{}][{}]", r, c));
    poses.push_back(m);
  }
  if (poses.size() != num_frames)
    throw InputError(
        path, "", "frames",
        fmt::format("has {} poses for a sequence of {} frames", poses.size(), num_frames));
  return poses;
}

std::vector<Eigen::Matrix4d> read_ego_pose_file(const std::string& path, std::size_t num_frames) {
  return parse_ego_poses(path, read_text_file(path), num_frames);
}

}  // namespace motbench
