#pragma once
// The data model every tracker and metric sees: a Sequence of frames in the tracking frame,
// with ground truth and, per detection source, detections. Readers convert file conventions
// in; writers convert out.

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/data/category.hpp"
#include "core/geometry/box.hpp"

namespace motbench {

// What a 4D radar saw inside a detection's box.
struct RadarSummary {
  int num_points = 0;
  double mean_radial_velocity = 0;  // ego-motion compensated, m/s
  double mean_rcs = 0;
  // As the radar measured it, relative to the moving sensor, m/s (when the source has it).
  std::optional<double> mean_relative_radial_velocity = std::nullopt;
  // The sample covariance (xx, xy, yy) of the points' (x, y) in the tracking frame, m^2, when
  // the source has point positions and the box holds two points or more.
  std::optional<std::array<double, 3>> point_covariance_xy = std::nullopt;
};

struct GroundTruthObject {
  int track_id = -1;  // -1 for DontCare regions
  Category category = Category::Other;
  std::string type;  // the dataset's own class name, kept for writing files back
  Box box;
  std::optional<ImageBox> image_box;
  double truncation = 0;
  int occlusion = 0;
  double alpha = -10;
  double score = 1;  // VoD label files carry a score column
};

struct Detection {
  Category category = Category::Other;
  Box box;
  double score = 1;
  std::optional<ImageBox> image_box;
  double alpha = -10;
  std::optional<std::array<double, 2>> velocity;  // (vx, vy) in the tracking frame, m/s
  std::optional<RadarSummary> radar;
};

// One output row of a tracker: a box reported under a track id in one frame.
struct TrackedObject {
  int track_id = 0;
  Category category = Category::Other;
  Box box;
  double score = 1;
  std::optional<ImageBox> image_box;
  double alpha = -10;
};

template <class T>
using PerFrame = std::vector<std::vector<T>>;

// KITTI calibration of one sequence: P2 (3 x 4) and velodyne -> rectified camera (4 x 4).
struct CameraCalibration {
  Eigen::Matrix<double, 3, 4> p2 = Eigen::Matrix<double, 3, 4>::Zero();
  Eigen::Matrix4d velo_to_cam = Eigen::Matrix4d::Identity();
};

struct Sequence {
  std::string name;
  std::vector<double> timestamps;                         // seconds, one per frame
  PerFrame<GroundTruthObject> ground_truth;               // one entry per frame
  std::map<std::string, PerFrame<Detection>> detections;  // by source name
  std::vector<Eigen::Matrix4d> ego_poses;                 // world <- ego per frame, or empty
  std::optional<CameraCalibration> calibration;

  std::size_t num_frames() const { return timestamps.size(); }
};

}  // namespace motbench
