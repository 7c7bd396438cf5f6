#include "trackers/castrack/kitti_lidar_tracking.hpp"

#include <cmath>
#include <numbers>

#include "core/io/input_error.hpp"

namespace motbench {

Detection to_kitti_lidar(const KittiLidarFrame& frame, const Detection& detection) {
  Detection d = detection;
  KittiCameraBox camera = to_kitti_camera(detection.box);
  // alpha = -10 is KITTI's "unknown"; real ones lie within a turn of rotation_y.
  if (std::abs(detection.alpha) <= 2 * std::numbers::pi)
    camera.rotation_y = detector_rotation_y(camera, detection.alpha);
  d.box = frame.to_lidar(camera);
  d.score = float32(detection.score);
  return d;
}

TrackedObject from_kitti_lidar(const KittiLidarFrame& frame, const TrackedObject& object) {
  TrackedObject o = object;
  const KittiCameraBox camera = frame.to_camera(object.box);
  o.image_box = frame.project(camera);
  o.box = from_kitti_camera(camera);
  return o;
}

const KittiLidarFrame& KittiLidarTrackingFrame::frame_of(const FrameContext& context) {
  if (!context.calibration)
    throw InputError("", "", "calibration",
                     "tracking in the KITTI lidar frame (\"frame\": \"kitti_lidar\") needs the "
                     "sequence's KITTI calibration; to track in the dataset's own frame, layer "
                     "{\"pipeline\": {\"frame\": \"dataset\"}} on it (--config FILE)");
  const CameraCalibration& c = *context.calibration;
  if (!calibration_ || calibration_->p2 != c.p2 || calibration_->velo_to_cam != c.velo_to_cam) {
    calibration_ = c;
    frame_.emplace(c);
  }
  return *frame_;
}

void KittiLidarTrackingFrame::to_tracking(const FrameContext& context,
                                          std::vector<Detection>& detections) {
  if (detections.empty()) return;
  const KittiLidarFrame& frame = frame_of(context);
  for (Detection& d : detections) d = to_kitti_lidar(frame, d);
}

void KittiLidarTrackingFrame::from_tracking(const FrameContext& context,
                                            std::span<TrackedObject> objects) {
  if (objects.empty()) return;
  const KittiLidarFrame& frame = frame_of(context);
  for (TrackedObject& o : objects) o = from_kitti_lidar(frame, o);
}

}  // namespace motbench
