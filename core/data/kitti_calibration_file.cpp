#include "core/data/kitti_calibration_file.hpp"

#include <fmt/format.h>

#include "core/io/text_file.hpp"
#include "core/io/text_table.hpp"

namespace motbench {

namespace {

// Reads `count` numbers after the key into `out` (row-major).
void read_numbers(const TextTable& t, std::string_view key, std::size_t count, double* out) {
  if (t.columns() != count + 1)
    t.fail(key, fmt::format("expected {} numbers, found {}", count, t.columns() - 1));
  for (std::size_t i = 0; i < count; ++i) out[i] = t.number(i + 1, key);
}

}  // namespace

CameraCalibration parse_kitti_calibration(const std::string& path, std::string_view content) {
  CameraCalibration c;
  Eigen::Matrix4d rect = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d velo = Eigen::Matrix4d::Identity();
  bool have_p2 = false, have_rect = false, have_velo = false;
  TextTable t(path, content, ' ');
  while (t.next()) {
    std::string_view key = t.text(0);
    if (key.ends_with(':')) key.remove_suffix(1);
    double v[12];
    const auto once = [&](bool& seen) {  // a second line would silently override the first
      if (seen) t.fail(key, "is given twice");
      seen = true;
    };
    if (key == "P2") {
      once(have_p2);
      read_numbers(t, key, 12, v);
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 4; ++k) c.p2(r, k) = v[r * 4 + k];
    } else if (key == "R_rect" || key == "R0_rect") {
      once(have_rect);
      read_numbers(t, key, 9, v);
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) rect(r, k) = v[r * 3 + k];
    } else if (key == "Tr_velo_cam" || key == "Tr_velo_to_cam") {
      once(have_velo);
      read_numbers(t, key, 12, v);
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 4; ++k) velo(r, k) = v[r * 4 + k];
    }
  }
  const auto missing = [&](const char* key) {
    throw InputError(path, "", key, "is missing from the calibration file");
  };
  if (!have_p2) missing("P2");
  if (!have_rect) missing("R_rect");
  if (!have_velo) missing("Tr_velo_cam");
  c.velo_to_cam = rect * velo;
  return c;
}

CameraCalibration read_kitti_calibration_file(const std::string& path) {
  return parse_kitti_calibration(path, read_text_file(path));
}

}  // namespace motbench
