#pragma once
// The evaluator's thin file layer: reads a seqmap and folders of KITTI-format tracking files
// (ground truth and tracker output, one SEQ.txt per sequence) in the protocol's convention into
// the in-memory inputs, checking them, then evaluates them.

#include <optional>
#include <string>
#include <vector>

#include "core/data/seqmap_file.hpp"
#include "core/eval/evaluation.hpp"

namespace motbench {

// The seqmap file (core/data/seqmap_file.hpp); throws InputError also when it lists no sequence.
std::vector<SeqmapEntry> read_seqmap(const std::string& path);

// One sequence's files read into memory.
struct LoadedSequence {
  std::string name;
  PerFrame<GroundTruthObject> ground_truth;
  PerFrame<TrackedObject> tracks;

  SequenceView view() const { return SequenceView{name, ground_truth, tracks}; }
};

// Reads the rows of a ground-truth or tracker file into frames. Types map through the protocol
// (an unknown type is an error); with `num_frames`, a frame outside 0 … num_frames-1 is an error;
// ids follow the one rule of core/data/track_id_check.hpp (at most once per frame and class).
// Errors name file, line and field.
// Boxes are those the protocol's evaluation reads: with Protocol::camera_frame_decimals, the
// camera-frame copies made from the rows as written (which a Box no longer knows: the file's
// unwrapped angle), so evaluate them with read_as_copies(settings), not rounded again.
PerFrame<GroundTruthObject> read_ground_truth_file(const std::string& path,
                                                   const Protocol& protocol,
                                                   std::optional<std::size_t> num_frames);
PerFrame<TrackedObject> read_tracker_file(const std::string& path, const Protocol& protocol,
                                          std::optional<std::size_t> num_frames);

struct EvalInputs {
  std::string gt_dir;      // GT_DIR/SEQ.txt
  std::string tracks_dir;  // TRACKS_DIR/SEQ.txt; a missing file counts as empty (warning)
  std::optional<std::string> seqmap;  // without: every GT_DIR/*.txt, frames up to the last seen
  // Instead of a seqmap file: the sequences and their frame counts (a dataset's split).
  std::optional<std::vector<SeqmapEntry>> sequences = std::nullopt;
};

struct FileEvaluation {
  Evaluation evaluation;
  std::vector<std::string> warnings;
};

// The settings for sequences read by these readers: no further camera-frame rounding.
EvalSettings read_as_copies(EvalSettings settings);

// Loads every sequence (files are read in parallel; the first error in sequence order is
// thrown) and evaluates them.
std::vector<LoadedSequence> load_sequences(const EvalInputs& inputs, const Protocol& protocol,
                                           std::vector<std::string>& warnings);
FileEvaluation evaluate_files(const EvalInputs& inputs, const EvalSettings& settings);

}  // namespace motbench
