#pragma once
// KittiTrackingFile: the rows of a KITTI tracking text file — ground truth (`label_02`, 17
// columns; View-of-Delft adds an 18th, score) or tracker results (18 columns, score last) —
// and the same rows written back. Boxes stay in the file's convention here; `box_of` converts.

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/data/category.hpp"
#include "core/data/sequence.hpp"
#include "core/geometry/box.hpp"

namespace motbench {

// Which frame a file's `h w l x y z rot` columns are in.
enum class FileConvention {
  KittiCamera,  // KITTI camera frame, bottom-centre location, rotation_y
  VodRadar,     // View-of-Delft radar frame, centre location, rot = -yaw - pi/2
};

// The category of a type name as files of this convention spell it (KITTI types, or the
// View-of-Delft names); nothing when unknown. And the name a writer uses for a category
// ("Car" / "car").
// The class mapping of a convention's files (kitti_type_mapping or vod_type_mapping): what
// parse_type applies, and what a dataset's profile states as its class mapping.
std::span<const TypeMapping> type_mapping(FileConvention convention);
std::optional<Category> parse_type(std::string_view type, FileConvention convention);
std::string_view type_name(Category category, FileConvention convention);
// "kitti-camera" or "vod-radar", for messages and run records.
std::string_view convention_name(FileConvention convention);

struct KittiTrackingRow {
  int frame = 0;
  int track_id = -1;
  std::string type;  // as written: "Car", "DontCare", "pedestrian", ...
  double truncation = 0;
  int occlusion = 0;
  double alpha = -10;
  ImageBox image_box;
  double h = 0, w = 0, l = 0, x = 0, y = 0, z = 0, rot = 0;
  std::optional<double> score;  // the 18th column, when present
  // Columns 19-21 (or 22) of a detections file, when present (motbench simulate writes them for
  // a sensor with Doppler): points in the box, mean compensated radial velocity (m/s), mean RCS
  // (dBsm) and, fourth, the mean radial velocity as the moving radar measured it.
  std::optional<RadarSummary> radar;
  std::size_t line = 0;  // line number in the file, for later error messages
};

struct KittiTrackingReadOptions {
  bool require_score = false;           // results files: 18 columns required
  bool require_sorted_frames = false;   // ground truth: frames must not decrease
  bool allow_nonpositive_size = false;  // DontCare rows carry -1 sizes in KITTI ground truth
  bool allow_radar = false;             // detections files: radar columns after the score
};

// Reads and checks every row: column count, numbers, integer frame and id, frame >= 0, finite
// values, positive sizes (except DontCare rows, whose 3D box is a placeholder). Throws
// InputError naming file, line and field.
std::vector<KittiTrackingRow> read_kitti_tracking_file(
    const std::string& path, const KittiTrackingReadOptions& options = {});
std::vector<KittiTrackingRow> parse_kitti_tracking(const std::string& path,
                                                   std::string_view content,
                                                   const KittiTrackingReadOptions& options = {});
// The same checks on the file at `path`, read in chunks, handing each row to `row` in file
// order instead of collecting them: readers that convert rows into their own objects need not
// hold the whole file, nor its rows, at once.
void read_each_kitti_tracking_row(const std::string& path, const KittiTrackingReadOptions& options,
                                  const std::function<void(const KittiTrackingRow&)>& row);
// The same on a file's `content`, named `path` in errors.
void parse_each_kitti_tracking_row(const std::string& path, std::string_view content,
                                   const KittiTrackingReadOptions& options,
                                   const std::function<void(const KittiTrackingRow&)>& row);

// How numbers are written: six decimals as KITTI does, or the shortest text that reads back
// as the same double (for files such as View-of-Delft's that carry full precision).
enum class NumberFormat { Fixed6, Shortest };

// One line (with '\n'): the 17 or 18 columns.
std::string format_kitti_tracking_row(const KittiTrackingRow& row,
                                      NumberFormat format = NumberFormat::Fixed6);

// The row's 3D box in the tracking frame, and the row fields for a tracking-frame box.
Box box_of(const KittiTrackingRow& row, FileConvention convention);
void set_box(KittiTrackingRow& row, const Box& box, FileConvention convention);

}  // namespace motbench
