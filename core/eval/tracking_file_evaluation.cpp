#include "core/eval/tracking_file_evaluation.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <iterator>

#include "core/data/kitti_tracking_file.hpp"
#include "core/io/input_error.hpp"
#include "core/io/text_table.hpp"

namespace motbench {

namespace {

namespace fs = std::filesystem;

std::string line_of(const KittiTrackingRow& r) {
  return std::to_string(r.line);
}

Category category_of(const KittiTrackingRow& r, const Protocol& p, const std::string& path) {
  const std::optional<Category> c = p.category_of_type(r.type);
  if (!c)
    throw InputError(path, line_of(r), "type",
                     fmt::format("unknown class name '{}' for the {} protocol", r.type, p.name));
  return *c;
}

void check_frame(const KittiTrackingRow& r, std::optional<std::size_t> num_frames,
                 const std::string& path) {
  if (num_frames && static_cast<std::size_t>(r.frame) >= *num_frames)
    throw InputError(path, line_of(r), "frame",
                     fmt::format("frame {} is outside the sequence (frames 0 … {} in the seqmap)",
                                 r.frame, *num_frames - 1));
}

// Duplicate (frame, class, id) among evaluated rows: an error naming both lines. The keys seen
// so far sit in one open-addressing table (a node per row, as in a std::map, would make this
// check one of the reader's largest costs).
class DuplicateIdCheck {
 public:
  explicit DuplicateIdCheck(std::string path) : path_(std::move(path)), slots_(1024) {}
  void add(const KittiTrackingRow& r, Category c) {
    if (r.track_id < 0 || c == Category::DontCare || c == Category::Other) return;
    if (2 * (used_ + 1) > slots_.size()) grow();
    Slot& slot = find(r.frame, c, r.track_id);
    if (slot.line != 0)
      throw InputError(path_, line_of(r), "id",
                       fmt::format("id {} occurs twice in frame {} for class {} (first on line {})",
                                   r.track_id, r.frame, category_name(c), slot.line));
    slot = Slot{r.frame, r.track_id, c, r.line};
    ++used_;
  }

 private:
  struct Slot {
    int frame = 0, id = 0;
    Category category = Category::Other;
    std::size_t line = 0;  // 0: empty (line numbers start at 1)
  };

  // The key's slot, or the empty slot where it belongs (the table is never full).
  Slot& find(int frame, Category c, int id) {
    const std::uint64_t key =
        (std::uint64_t{static_cast<std::uint32_t>(frame)} << 32) | static_cast<std::uint32_t>(id);
    const std::size_t mask = slots_.size() - 1;
    std::uint64_t h = (key ^ (static_cast<std::uint64_t>(c) << 56)) * 0x9E3779B97F4A7C15ull;
    std::size_t k = static_cast<std::size_t>(h ^ (h >> 31));
    for (;; ++k) {
      Slot& s = slots_[k & mask];
      if (s.line == 0 || (s.frame == frame && s.id == id && s.category == c)) return s;
    }
  }
  void grow() {
    std::vector<Slot> old(slots_.size() * 2);
    old.swap(slots_);
    for (const Slot& s : old)
      if (s.line != 0) find(s.frame, s.category, s.id) = s;
  }

  std::string path_;
  std::vector<Slot> slots_;  // size a power of two, at most half full
  std::size_t used_ = 0;
};

// Sorts objects into frames. A file's rows of one frame usually come together, so they are
// gathered in one scratch vector and moved into their frame at its exact size: growing each
// frame's vector row by row would allocate and move several times per frame.
template <class T>
class FrameCollector {
 public:
  explicit FrameCollector(std::optional<std::size_t> num_frames) {
    if (num_frames) frames_.resize(*num_frames);
  }
  void add(int frame, T object) {
    if (frame != frame_) flush();
    frame_ = frame;
    pending_.push_back(std::move(object));
  }
  PerFrame<T> finish() {
    flush();
    return std::move(frames_);
  }

 private:
  void flush() {
    if (pending_.empty()) return;
    const auto f = static_cast<std::size_t>(frame_);
    if (f >= frames_.size()) frames_.resize(f + 1);
    std::vector<T>& out = frames_[f];
    if (out.empty()) out.reserve(pending_.size());  // else a frame seen again: let it grow
    std::move(pending_.begin(), pending_.end(), std::back_inserter(out));
    pending_.clear();
  }

  PerFrame<T> frames_;
  std::vector<T> pending_;
  int frame_ = -1;
};

// The box the protocol's evaluation reads for a row: its camera-frame copy when it has one.
Box evaluated_box(const KittiTrackingRow& r, const Protocol& p) {
  if (p.camera_frame_decimals)
    return camera_frame_rounded(r, p.convention, *p.camera_frame_decimals);
  return box_of(r, p.convention);
}

KittiTrackingReadOptions read_options() {
  KittiTrackingReadOptions o;
  o.allow_nonpositive_size = true;  // DontCare rows carry -1 placeholder sizes
  return o;
}

}  // namespace

std::vector<SeqmapEntry> read_seqmap(const std::string& path) {
  std::vector<SeqmapEntry> out = read_seqmap_file(path);
  if (out.empty()) throw InputError(path, "", "", "the seqmap lists no sequence");
  return out;
}

namespace {

// The checks both sides share (frame range, class name, one id per class and frame), then
// make(row, category) builds the side's object.
template <class Object, class Make>
PerFrame<Object> read_objects(const std::string& path, const Protocol& protocol,
                              std::optional<std::size_t> num_frames, Make make) {
  FrameCollector<Object> frames(num_frames);
  DuplicateIdCheck duplicates(path);
  read_each_kitti_tracking_row(path, read_options(), [&](const KittiTrackingRow& r) {
    check_frame(r, num_frames, path);
    const Category category = category_of(r, protocol, path);
    duplicates.add(r, category);
    frames.add(r.frame, make(r, category));
  });
  return frames.finish();
}

}  // namespace

PerFrame<GroundTruthObject> read_ground_truth_file(const std::string& path,
                                                   const Protocol& protocol,
                                                   std::optional<std::size_t> num_frames) {
  return read_objects<GroundTruthObject>(path, protocol, num_frames,
                                         [&](const KittiTrackingRow& r, Category category) {
                                           GroundTruthObject g;
                                           g.track_id = r.track_id;
                                           g.category = category;
                                           g.type = r.type;
                                           g.box = evaluated_box(r, protocol);
                                           g.image_box = r.image_box;
                                           g.truncation = r.truncation;
                                           g.occlusion = r.occlusion;
                                           g.alpha = r.alpha;
                                           g.score = r.score.value_or(1.0);
                                           return g;
                                         });
}

PerFrame<TrackedObject> read_tracker_file(const std::string& path, const Protocol& protocol,
                                          std::optional<std::size_t> num_frames) {
  return read_objects<TrackedObject>(path, protocol, num_frames,
                                     [&](const KittiTrackingRow& r, Category category) {
                                       TrackedObject o;
                                       o.track_id = r.track_id;
                                       o.category = category;
                                       o.box = evaluated_box(r, protocol);
                                       o.score = r.score.value_or(1.0);
                                       o.image_box = r.image_box;
                                       o.alpha = r.alpha;
                                       return o;
                                     });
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

// One sequence's two files; `missing_tracks` is set when its tracker file does not exist.
LoadedSequence load_sequence(const EvalInputs& in, const SeqmapEntry& e, const Protocol& protocol,
                             bool& missing_tracks) {
  const bool known_frames = in.seqmap || in.sequences;
  const std::optional<std::size_t> n =
      known_frames ? std::optional<std::size_t>(e.num_frames) : std::nullopt;
  LoadedSequence s;
  s.name = e.sequence;
  const std::string gt_path = (fs::path(in.gt_dir) / (e.sequence + ".txt")).string();
  if (!fs::is_regular_file(gt_path))
    throw InputError(gt_path, "", "", "ground-truth file not found");
  s.ground_truth = read_ground_truth_file(gt_path, protocol, n);
  const std::string tr_path = (fs::path(in.tracks_dir) / (e.sequence + ".txt")).string();
  missing_tracks = !fs::is_regular_file(tr_path);
  if (!missing_tracks) s.tracks = read_tracker_file(tr_path, protocol, n);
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
  tbb::parallel_for(std::size_t{0}, entries.size(), [&](std::size_t i) {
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
                             metrics[i] = evaluate_sequence(s.view(), copies);
                           });
  out.evaluation = combine_sequences(copies, std::move(metrics));
  out.evaluation.settings = settings;
  return out;
}

}  // namespace motbench
