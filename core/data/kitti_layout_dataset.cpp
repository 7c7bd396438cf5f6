#include "core/data/kitti_layout_dataset.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "core/data/ab3dmot_detection_file.hpp"
#include "core/data/ego_pose_file.hpp"
#include "core/data/ground_truth_file.hpp"
#include "core/data/kitti_calibration_file.hpp"
#include "core/data/labels_as_detections.hpp"
#include "core/data/seqmap_file.hpp"
#include "core/data/smurf_detection_file.hpp"
#include "core/data/tracking_results_file.hpp"
#include "core/io/input_error.hpp"

namespace motbench {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kSeqmap = "evaluate_tracking.seqmap";
constexpr std::string_view kResultsPrefix = "results:";
constexpr double kFramePeriod = 0.1;  // KITTI and View-of-Delft record at 10 Hz

// The class folders of an AB3DMOT source, in the order detections are merged.
constexpr std::string_view kCsvClassSuffixes[] = {"_Car", "_Pedestrian", "_Cyclist"};

bool is_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

std::vector<fs::path> sorted_entries(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

bool has_file_with_extension(const fs::path& dir, std::string_view ext) {
  for (const fs::path& p : sorted_entries(dir))
    if (p.extension() == ext) return true;
  return false;
}

[[noreturn]] void unknown(std::string_view field, const std::string& what) {
  throw InputError("", "", std::string(field), what);
}

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

KittiLayout detect_kitti_layout(const std::string& root, const std::string& name) {
  KittiLayout layout{name, root, FileConvention::KittiCamera, "kitti"};
  if (is_file(fs::path(root) / "frames_info.json")) {
    layout.convention = FileConvention::VodRadar;
    layout.protocol = "vod";
  } else if (is_file(fs::path(root) / "sensor.json")) {
    layout.protocol = "vod";  // written by `motbench simulate`: detections have no image boxes
  }
  return layout;
}

KittiLayoutDataset::KittiLayoutDataset(KittiLayout layout) : layout_(std::move(layout)) {
  const fs::path root(layout_.root);
  std::error_code ec;
  if (!fs::is_directory(root / "label_02", ec))
    throw InputError(layout_.root, "", "", "is not a dataset in KITTI layout (no label_02 folder)");

  std::map<std::string, std::vector<std::string>> named;  // split -> labelled sequences
  std::map<std::string, std::string> frames_source;       // sequence -> seqmap that set it
  bool any_seqmap = false;
  for (const fs::path& p : sorted_entries(root)) {
    const std::string file = p.filename().string();
    if (!file.starts_with(kSeqmap) || !is_file(p)) continue;
    const std::string suffix = file.substr(kSeqmap.size());
    if (!suffix.empty() && suffix[0] != '.') continue;
    any_seqmap = true;
    const std::string split = suffix.empty() ? "" : suffix.substr(1);
    for (const SeqmapEntry& e : read_seqmap_file(p.string())) {
      if (!is_file(label_path(e.sequence))) continue;  // e.g. View-of-Delft's unlabelled test clips
      const auto [it, inserted] = frames_.emplace(e.sequence, e.num_frames);
      if (!inserted && it->second != e.num_frames)
        throw InputError(p.string(), "", "frames",
                         fmt::format("sequence {} has {} frames here but {} in {}", e.sequence,
                                     e.num_frames, it->second, frames_source[e.sequence]));
      frames_source.emplace(e.sequence, p.string());
      if (!split.empty() && split != "training") named[split].push_back(e.sequence);
    }
  }
  if (!any_seqmap) throw InputError(layout_.root, "", "", "has no evaluate_tracking.seqmap file");

  std::vector<std::string> all;
  for (const auto& [seq, n] : frames_) all.push_back(seq);
  splits_.emplace_back("all", all);
  if (!named.contains("train") && named.contains("val")) {
    std::vector<std::string> train;
    for (const auto& seq : all)
      if (std::find(named["val"].begin(), named["val"].end(), seq) == named["val"].end())
        train.push_back(seq);
    named["train"] = train;
  }
  for (const char* first : {"train", "val"})
    if (auto it = named.find(first); it != named.end() && !it->second.empty())
      splits_.emplace_back(first, it->second);
  for (const auto& [split, seqs] : named)
    if (split != "train" && split != "val" && !seqs.empty()) splits_.emplace_back(split, seqs);

  for (const fs::path& dir : sorted_entries(root / "detections")) {
    if (!fs::is_directory(dir, ec)) continue;
    const std::string folder = dir.filename().string();
    const auto suffix = std::find_if(std::begin(kCsvClassSuffixes), std::end(kCsvClassSuffixes),
                                     [&](std::string_view s) { return folder.ends_with(s); });
    if (suffix != std::end(kCsvClassSuffixes)) {
      const std::string base = folder.substr(0, folder.size() - suffix->size());
      if (std::any_of(sources_.begin(), sources_.end(),
                      [&](const Source& s) { return s.name == base; }))
        continue;
      Source s{base, SourceFormat::Ab3dmotCsv, {}};
      for (std::string_view cls : kCsvClassSuffixes)
        s.dirs.push_back((root / "detections" / (base + std::string(cls))).string());
      sources_.push_back(std::move(s));
    } else if (has_file_with_extension(dir, ".json")) {
      sources_.push_back(Source{folder, SourceFormat::SmurfJson, {dir.string()}});
    } else {
      sources_.push_back(Source{folder, SourceFormat::KittiTracking, {dir.string()}});
    }
  }
}

std::string KittiLayoutDataset::label_path(const std::string& sequence) const {
  return (fs::path(layout_.root) / "label_02" / (sequence + ".txt")).string();
}

std::vector<std::string> KittiLayoutDataset::splits() const {
  std::vector<std::string> names;
  for (const auto& [name, seqs] : splits_) names.push_back(name);
  return names;
}

std::vector<std::string> KittiLayoutDataset::sequences(const std::string& split) const {
  for (const auto& [name, seqs] : splits_)
    if (name == split) return seqs;
  unknown("split", fmt::format("unknown split '{}' of dataset {} (available: {})", split,
                               layout_.name, join(splits())));
}

std::size_t KittiLayoutDataset::num_frames(const std::string& sequence) const {
  const auto it = frames_.find(sequence);
  if (it == frames_.end())
    unknown("sequence", fmt::format("unknown sequence '{}' of dataset {}", sequence, layout_.name));
  return it->second;
}

std::vector<std::string> KittiLayoutDataset::detection_sources() const {
  std::vector<std::string> names;
  for (const Source& s : sources_) names.push_back(s.name);
  names.emplace_back("labels");
  return names;
}

KittiLayoutDataset::ResolvedSource KittiLayoutDataset::resolve(const std::string& sequence,
                                                               const std::string& source) const {
  const std::string file = sequence + ".txt";
  if (source.starts_with(kResultsPrefix)) {
    const fs::path dir(source.substr(kResultsPrefix.size()));
    ResolvedSource r{SourceFormat::KittiTracking, {}};
    if (is_file(dir / file)) r.files.push_back((dir / file).string());
    return r;
  }
  for (const Source& s : sources_) {
    if (s.name != source) continue;
    ResolvedSource r{s.format, {}};
    const std::string name = s.format == SourceFormat::SmurfJson ? sequence + ".json" : file;
    for (const std::string& dir : s.dirs)
      if (is_file(fs::path(dir) / name)) r.files.push_back((fs::path(dir) / name).string());
    return r;
  }
  unknown("detections",
          fmt::format("unknown detection source '{}' of dataset {} (available: {}, or results:DIR)",
                      source, layout_.name, join(detection_sources())));
}

bool KittiLayoutDataset::has_detections(const std::string& sequence,
                                        const std::string& source) const {
  if (is_labels_source(source)) return frames_.contains(sequence);
  return frames_.contains(sequence) && !resolve(sequence, source).files.empty();
}

PerFrame<Detection> KittiLayoutDataset::read_detections(const ResolvedSource& source,
                                                        std::size_t num_frames) const {
  PerFrame<Detection> frames(num_frames);
  for (const std::string& file : source.files) {
    switch (source.format) {
      case SourceFormat::Ab3dmotCsv:
        append_detections(frames, read_ab3dmot_detection_file(file, num_frames));
        break;
      case SourceFormat::KittiTracking:
        append_detections(
            frames, read_tracking_results_as_detections(file, num_frames, layout_.convention));
        break;
      case SourceFormat::SmurfJson:
        append_detections(frames, read_smurf_detection_file(file, num_frames).detections);
        break;
    }
  }
  return frames;
}

std::vector<double> KittiLayoutDataset::timestamps(const std::string& sequence,
                                                   std::size_t num_frames) const {
  for (const Source& s : sources_) {
    if (s.format != SourceFormat::SmurfJson) continue;
    const fs::path json = fs::path(s.dirs.front()) / (sequence + ".json");
    if (is_file(json)) return read_smurf_detection_file(json.string(), num_frames).timestamps;
  }
  std::vector<double> t(num_frames);
  for (std::size_t k = 0; k < num_frames; ++k) t[k] = static_cast<double>(k) * kFramePeriod;
  return t;
}

Sequence KittiLayoutDataset::load(const std::string& sequence,
                                  const std::vector<std::string>& sources) const {
  const std::size_t n = num_frames(sequence);
  Sequence seq;
  seq.name = sequence;
  seq.ground_truth = read_ground_truth_file(label_path(sequence), n, layout_.convention);
  seq.timestamps = timestamps(sequence, n);
  const fs::path root(layout_.root);
  if (const fs::path calib = root / "calib" / (sequence + ".txt"); is_file(calib))
    seq.calibration = read_kitti_calibration_file(calib.string());
  if (const fs::path poses = root / "poses" / (sequence + ".txt"); is_file(poses))
    seq.ego_poses = read_ego_pose_file(poses.string(), n);
  for (const std::string& source : sources) {
    if (is_labels_source(source)) {
      seq.detections[source] = labels_as_detections(seq.ground_truth, parse_labels_source(source));
      continue;
    }
    const ResolvedSource r = resolve(sequence, source);
    if (r.files.empty())
      unknown("detections",
              fmt::format("source '{}' of dataset {} has no detections for sequence {}", source,
                          layout_.name, sequence));
    seq.detections[source] = read_detections(r, n);
  }
  return seq;
}

std::optional<std::string> files_root(const Dataset& dataset) {
  if (const auto* files = dynamic_cast<const KittiLayoutDataset*>(&dataset)) return files->root();
  return std::nullopt;
}

}  // namespace motbench
