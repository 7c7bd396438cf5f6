#pragma once
// KittiLayoutDataset: a dataset stored as a folder in KITTI tracking layout — `label_02/SEQ.txt`,
// `evaluate_tracking.seqmap*`, `detections/<source>...`, optional `calib/` and `poses/` — read
// lazily, one sequence per load. KITTI itself, View-of-Delft and any exported folder are this.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/data/dataset.hpp"

namespace motbench {

// How to read a folder: its name, its file convention and its evaluation protocol.
struct KittiLayout {
  std::string name;
  std::string root;
  FileConvention convention = FileConvention::KittiCamera;
  std::string protocol = "kitti";
};

// View-of-Delft (radar convention, `vod` protocol) when the folder holds `frames_info.json`;
// a simulation written by `motbench simulate` (camera convention, `vod` protocol: BEV centre
// distance, as its detections have no image boxes) when it holds `sensor.json`; else KITTI
// (camera convention, `kitti` protocol).
KittiLayout detect_kitti_layout(const std::string& root, const std::string& name);

// Splits: `all` = every sequence of any seqmap that has a label file, sorted; one split per
// `evaluate_tracking.seqmap.X` (X = train, val, test, ...; `training` is `all`), keeping the
// labelled sequences, empty splits left out; `train` = all minus val when there is no
// `.train` seqmap. Detection sources, from `detections/`: `NAME_Car`, `NAME_Pedestrian`,
// `NAME_Cyclist` folders = AB3DMOT CSV source NAME; a folder of SEQ.json = SMURF source; any
// other folder of SEQ.txt = KITTI tracking format source; and always `labels` (see
// labels_as_detections.hpp for its options). `results:DIR` reads KITTI tracking results from
// DIR/SEQ.txt as detections. Timestamps: frame x 0.1 s, or `time_stamp_info` of a SMURF JSON
// where the sequence has one.
class KittiLayoutDataset final : public Dataset {
 public:
  // Reads the seqmaps and lists the sources; throws InputError when the folder is not in
  // KITTI layout or its seqmaps disagree.
  explicit KittiLayoutDataset(KittiLayout layout);

  std::string name() const override { return layout_.name; }
  std::vector<std::string> splits() const override;
  std::vector<std::string> sequences(const std::string& split) const override;
  std::size_t num_frames(const std::string& sequence) const override;
  std::vector<std::string> detection_sources() const override;
  bool has_detections(const std::string& sequence, const std::string& source) const override;
  Sequence load(const std::string& sequence,
                const std::vector<std::string>& sources) const override;
  FileConvention convention() const override { return layout_.convention; }
  std::string protocol() const override { return layout_.protocol; }

  const std::string& root() const { return layout_.root; }

 private:
  enum class SourceFormat { Ab3dmotCsv, KittiTracking, SmurfJson };
  struct Source {
    std::string name;
    SourceFormat format;
    std::vector<std::string> dirs;  // one per class for CSV, else one
  };
  struct ResolvedSource {
    SourceFormat format;
    std::vector<std::string> files;  // the files of one sequence that exist
  };

  ResolvedSource resolve(const std::string& sequence, const std::string& source) const;
  PerFrame<Detection> read_detections(const ResolvedSource& source, std::size_t num_frames) const;
  std::vector<double> timestamps(const std::string& sequence, std::size_t num_frames) const;
  std::string label_path(const std::string& sequence) const;

  KittiLayout layout_;
  std::map<std::string, std::size_t> frames_;  // labelled sequences -> frame count
  std::vector<std::pair<std::string, std::vector<std::string>>> splits_;
  std::vector<Source> sources_;
};

// The folder of a dataset's files (kitti, vod, an exported folder), where files beside them
// (label_02/, radar/) are found; none for a dataset held in memory (synthetic).
std::optional<std::string> files_root(const Dataset& dataset);

}  // namespace motbench
