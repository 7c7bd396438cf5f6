#pragma once
// Dataset: a named set of sequences with splits, detection sources, a file convention and an
// evaluation protocol. Sequences load lazily, one at a time, so a study over many sequences
// never holds all of them. Implementations: KITTI, View-of-Delft, a KITTI-layout folder
// (core/data) and the built-in synthetic benchmark (core/sim).

#include <memory>
#include <string>
#include <vector>

#include "core/data/kitti_tracking_file.hpp"
#include "core/data/sequence.hpp"

namespace motbench {

class Dataset {
 public:
  virtual ~Dataset() = default;

  virtual std::string name() const = 0;
  // Split names this dataset knows ("all" always, usually "train" and "val").
  virtual std::vector<std::string> splits() const = 0;
  // Sequence names of a split, in a fixed order; throws InputError for an unknown split.
  virtual std::vector<std::string> sequences(const std::string& split) const = 0;
  virtual std::size_t num_frames(const std::string& sequence) const = 0;
  // Detection source names ("pointrcnn", "labels", ...).
  virtual std::vector<std::string> detection_sources() const = 0;
  // Whether `source` has detections for `sequence` (SMURF covers two VoD clips only).
  virtual bool has_detections(const std::string& sequence, const std::string& source) const = 0;
  // Ground truth plus the requested detection sources of one sequence, in the tracking frame.
  virtual Sequence load(const std::string& sequence,
                        const std::vector<std::string>& sources) const = 0;

  // How files of this dataset write boxes, and which evaluation protocol it uses by default
  // ("kitti" or "vod").
  virtual FileConvention convention() const = 0;
  virtual std::string protocol() const = 0;
};

// The sequences of `split` that have detections of `source`, in split order.
inline std::vector<std::string> sequences_with_detections(const Dataset& dataset,
                                                          const std::string& split,
                                                          const std::string& source) {
  std::vector<std::string> out;
  for (const std::string& name : dataset.sequences(split))
    if (dataset.has_detections(name, source)) out.push_back(name);
  return out;
}

}  // namespace motbench
