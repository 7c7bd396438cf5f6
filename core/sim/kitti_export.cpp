#include "core/sim/kitti_export.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "core/data/ground_truth_file.hpp"
#include "core/data/kitti_tracking_file.hpp"
#include "core/io/text_file.hpp"

namespace motbench::sim {

std::string format_kitti_detections(const PerFrame<Detection>& frames) {
  std::string out;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    for (const Detection& d : frames[f]) {
      KittiTrackingRow r;
      r.frame = static_cast<int>(f);
      r.track_id = -1;
      r.type = std::string(kitti_type_name(d.category));
      r.alpha = d.alpha;
      r.image_box = image_box_or_unknown(d.image_box);
      set_box(r, d.box, FileConvention::KittiCamera);
      r.score = d.score;
      r.radar = d.radar;
      out += format_kitti_tracking_row(r);
    }
  }
  return out;
}

std::string format_ego_poses(const std::vector<Eigen::Matrix4d>& poses) {
  std::string out;
  for (const Eigen::Matrix4d& p : poses) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c)
        out += fmt::format("{}{:.9f}", r == 0 && c == 0 ? "" : " ", p(r, c));
    out += '\n';
  }
  return out;
}

namespace {

// KITTI's spelling of a ground-truth type, whatever the source dataset wrote: View-of-Delft's
// "car" becomes "Car", its "bicycle" or "rider" (ignored classes) "Misc"; KITTI's own Truck,
// Tram and Misc stay.
std::string kitti_type(const GroundTruthObject& o) {
  if (o.category == Category::Other) {
    const auto c = parse_kitti_type(o.type);
    return c && *c == Category::Other ? o.type : std::string(kitti_type_name(Category::Other));
  }
  return std::string(kitti_type_name(o.category));
}

std::string seqmap_lines(std::span<const Sequence> sequences,
                         const std::vector<std::string>* only = nullptr) {
  std::string out;
  for (const Sequence& s : sequences)
    if (!only || std::find(only->begin(), only->end(), s.name) != only->end())
      out += fmt::format("{} empty 000000 {:06d}\n", s.name, s.num_frames());
  return out;
}

}  // namespace

void write_kitti_simulation(
    const std::string& dir, std::span<const Sequence> sequences,
    std::span<const NamedSensor> sensors,
    std::span<const std::pair<std::string, std::vector<std::string>>> splits) {
  for (const Sequence& s : sequences) {
    PerFrame<GroundTruthObject> gt = s.ground_truth;
    for (auto& frame : gt)
      for (GroundTruthObject& o : frame) o.type = kitti_type(o);
    write_file_atomically(dir + "/label_02/" + s.name + ".txt",
                          format_ground_truth(gt, FileConvention::KittiCamera));
    for (const NamedSensor& sensor : sensors)
      write_file_atomically(dir + "/detections/" + sensor.name + "/" + s.name + ".txt",
                            format_kitti_detections(s.detections.at(sensor.name)));
    if (!s.ego_poses.empty() && s.ego_poses.size() == s.num_frames())
      write_file_atomically(dir + "/poses/" + s.name + ".txt", format_ego_poses(s.ego_poses));
  }
  write_file_atomically(dir + "/evaluate_tracking.seqmap", seqmap_lines(sequences));
  for (const auto& [split, names] : splits)
    write_file_atomically(dir + "/evaluate_tracking.seqmap." + split,
                          seqmap_lines(sequences, &names));
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    const std::string json = sensor_model_to_json(sensors[i].model).dump(2) + "\n";
    if (i == 0) write_file_atomically(dir + "/sensor.json", json);
    write_file_atomically(dir + "/sensors/" + sensors[i].name + ".json", json);
  }
}

void write_kitti_simulation(const std::string& dir, std::span<const Sequence> sequences,
                            const std::string& source, const SensorModel& model) {
  const NamedSensor sensor{source, model};
  write_kitti_simulation(dir, sequences, std::span(&sensor, 1));
}

}  // namespace motbench::sim
