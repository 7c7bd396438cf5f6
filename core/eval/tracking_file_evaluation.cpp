#include "core/eval/tracking_file_evaluation.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <cstdint>
#include <exception>
#include <filesystem>

#include "core/data/kitti_object_file.hpp"
#include "core/io/input_error.hpp"
#include "core/io/text_table.hpp"

namespace motbench {

namespace {

namespace fs = std::filesystem;

// The box the protocol's evaluation reads for a row: its camera-frame copy when it has one.
Box evaluated_box(const KittiTrackingRow& r, const Protocol& p) {
  if (p.camera_frame_decimals)
    return camera_frame_rounded(r, p.convention, *p.camera_frame_decimals);
  return box_of(r, p.convention);
}

// The evaluator reads files as TrackEval does: frames in any order, negative ids allowed (they
// take no part in the id rule); the frame range and the id rule as everywhere.
KittiObjectRules evaluation_rules(const Protocol& protocol, std::optional<std::size_t> num_frames) {
  KittiObjectRules rules;
  rules.convention = protocol.convention;
  rules.num_frames = num_frames;
  return rules;
}

// The raw image box: TrackEval keeps -1 -1 -1 -1 as a box of height 0 (its min-height rule
// removes such tracker rows).
template <class Object>
auto evaluated_object(const Protocol& protocol) {
  return [&protocol](const KittiTrackingRow& r, Category category) {
    return kitti_object<Object>(r, category, evaluated_box(r, protocol), r.image_box);
  };
}

}  // namespace

std::vector<SeqmapEntry> read_seqmap(const std::string& path) {
  std::vector<SeqmapEntry> out = read_seqmap_file(path);
  if (out.empty()) throw InputError(path, "", "", "the seqmap lists no sequence");
  return out;
}

PerFrame<GroundTruthObject> read_ground_truth_file(const std::string& path,
                                                   const Protocol& protocol,
                                                   std::optional<std::size_t> num_frames) {
  return read_kitti_objects<GroundTruthObject>(path, evaluation_rules(protocol, num_frames),
                                               evaluated_object<GroundTruthObject>(protocol));
}

PerFrame<TrackedObject> read_tracker_file(const std::string& path, const Protocol& protocol,
                                          std::optional<std::size_t> num_frames) {
  return read_kitti_objects<TrackedObject>(path, evaluation_rules(protocol, num_frames),
                                           evaluated_object<TrackedObject>(protocol));
}

namespace {

// The sequences to read: the given ones, the seqmap's, or every GT_DIR/*.txt in name order.
std::vector<SeqmapEntry> sequence_entries(const EvalInputs& in) {
  if (in.sequences) return *in.sequences;
  if (in.seqmap) return read_seqmap(*in.seqmap);
  if (!fs::is_directory(in.gt_dir)) throw InputError(in.gt_dir, "", "", "not a folder");
  std::vector<SeqmapEntry> entries;
  for (const auto& f : fs::directory_iterator(in.gt_dir))
    if (f.is_regular_file() && f.path().extension() == ".txt")
      entries.push_back(SeqmapEntry{f.path().stem().string(), 0});
  std::sort(entries.begin(), entries.end(),
            [](const SeqmapEntry& a, const SeqmapEntry& b) { return a.sequence < b.sequence; });
  if (entries.empty())
    throw InputError(in.gt_dir, "", "", "no ground-truth file (*.txt) in the folder");
  return entries;
}

std::string gt_file(const EvalInputs& in, const SeqmapEntry& e) {
  return (fs::path(in.gt_dir) / (e.sequence + ".txt")).string();
}
std::string tracker_file(const EvalInputs& in, const SeqmapEntry& e) {
  return (fs::path(in.tracks_dir) / (e.sequence + ".txt")).string();
}

// The sequences' indices, largest files first: started first, the longest task does not leave
// the other threads idle at the end.
std::vector<std::size_t> largest_first(const EvalInputs& in,
                                       const std::vector<SeqmapEntry>& entries) {
  std::vector<std::uintmax_t> bytes(entries.size(), 0);
  for (std::size_t i = 0; i < entries.size(); ++i)
    for (const std::string& f : {gt_file(in, entries[i]), tracker_file(in, entries[i])}) {
      std::error_code ec;
      const std::uintmax_t b = fs::file_size(f, ec);
      if (!ec) bytes[i] += b;
    }
  std::vector<std::size_t> order(entries.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return bytes[a] > bytes[b]; });
  return order;
}

// One sequence's two files; `missing_tracks` is set when its tracker file does not exist.
LoadedSequence load_sequence(const EvalInputs& in, const SeqmapEntry& e, const Protocol& protocol,
                             bool& missing_tracks) {
  const bool known_frames = in.seqmap || in.sequences;
  const std::optional<std::size_t> n =
      known_frames ? std::optional<std::size_t>(e.num_frames) : std::nullopt;
  LoadedSequence s;
  s.name = e.sequence;
  const std::string gt_path = gt_file(in, e), tr_path = tracker_file(in, e);
  if (!fs::is_regular_file(gt_path))
    throw InputError(gt_path, "", "", "ground-truth file not found");
  missing_tracks = !fs::is_regular_file(tr_path);
  // The two files are read side by side; the ground truth's error, if any, is the one thrown.
  std::exception_ptr tracks_error;
  tbb::parallel_invoke([&] { s.ground_truth = read_ground_truth_file(gt_path, protocol, n); },
                       [&] {
                         try {
                           if (!missing_tracks) s.tracks = read_tracker_file(tr_path, protocol, n);
                         } catch (...) {
                           tracks_error = std::current_exception();
                         }
                       });
  if (tracks_error) std::rethrow_exception(tracks_error);
  // Without a seqmap the sequence ends at the last frame either side shows.
  const std::size_t frames = std::max(s.ground_truth.size(), s.tracks.size());
  s.ground_truth.resize(n.value_or(frames));
  s.tracks.resize(n.value_or(frames));
  return s;
}

// Runs `work(i, sequence)` on every loaded sequence in parallel (each sequence is read in its
// own task and released after it), then throws the first error in sequence order and reports
// the missing tracker files in that order.
template <class Work>
void for_each_loaded_sequence(const EvalInputs& in, const Protocol& protocol,
                              const std::vector<SeqmapEntry>& entries,
                              std::vector<std::string>& warnings, Work work) {
  std::vector<std::exception_ptr> errors(entries.size());
  std::vector<char> missing_tracks(entries.size(), 0);
  const std::vector<std::size_t> order = largest_first(in, entries);
  tbb::parallel_for(std::size_t{0}, order.size(), [&](std::size_t k) {
    const std::size_t i = order[k];
    try {
      bool missing = false;
      work(i, load_sequence(in, entries[i], protocol, missing));
      missing_tracks[i] = missing;
    } catch (...) {
      errors[i] = std::current_exception();
    }
  });
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (errors[i]) std::rethrow_exception(errors[i]);
    if (missing_tracks[i])
      warnings.push_back(fmt::format("no tracker file {}.txt in {}: sequence {} counted as empty",
                                     entries[i].sequence, in.tracks_dir, entries[i].sequence));
  }
}

}  // namespace

std::vector<LoadedSequence> load_sequences(const EvalInputs& in, const Protocol& protocol,
                                           std::vector<std::string>& warnings) {
  const std::vector<SeqmapEntry> entries = sequence_entries(in);
  std::vector<LoadedSequence> out(entries.size());
  for_each_loaded_sequence(in, protocol, entries, warnings,
                           [&](std::size_t i, LoadedSequence s) { out[i] = std::move(s); });
  return out;
}

EvalSettings read_as_copies(EvalSettings settings) {
  settings.protocol.camera_frame_decimals.reset();
  return settings;
}

FileEvaluation evaluate_files(const EvalInputs& inputs, const EvalSettings& settings) {
  // Each sequence is evaluated as soon as it is read and then released: the next sequence
  // reuses its memory, where holding every file at once would need fresh memory for all, and
  // first-touched memory is the largest cost of reading.
  FileEvaluation out;
  const std::vector<SeqmapEntry> entries = sequence_entries(inputs);
  const EvalSettings copies = read_as_copies(settings);
  std::vector<SequenceMetrics> metrics(entries.size());
  for_each_loaded_sequence(inputs, settings.protocol, entries, out.warnings,
                           [&](std::size_t i, const LoadedSequence& s) {
                             metrics[i] = evaluate_sequence(s.view(), copies, ClassOrder::Parallel);
                           });
  out.evaluation = combine_sequences(copies, std::move(metrics));
  out.evaluation.settings = settings;
  return out;
}

}  // namespace motbench
