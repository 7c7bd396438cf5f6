#pragma once
// A sequence viewer page built as `motbench show` builds it — a dataset's sequence tracked by
// presets — for the viewer's unit tests and its browser test.

#include <memory>
#include <string>
#include <vector>

#include "core/datasets/dataset_catalogue.hpp"
#include "core/eval/protocol.hpp"
#include "results/sequence_view.hpp"
#include "trackers/config/tracker_config.hpp"
#include "trackers/sequence_tracking.hpp"

namespace motbench::test {

struct ViewCase {
  std::unique_ptr<Sequence> sequence;
  SequenceViewPage page;
};

struct PresetRun {
  std::string preset, params;
};

inline ViewCase view_case(const std::string& dataset_name, const std::string& data_root,
                          const std::string& source, const std::string& sequence,
                          const std::vector<PresetRun>& runs) {
  const std::unique_ptr<Dataset> dataset = open_dataset(dataset_name, data_root);
  ViewCase c;
  c.sequence = std::make_unique<Sequence>(dataset->load(sequence, {source}));
  c.page.title = dataset_name + " " + source + " " + sequence;
  c.page.command = "motbench show --sequence " + sequence;
  c.page.sequence = c.sequence.get();
  c.page.source = source;
  c.page.settings = default_settings(*find_protocol(dataset->protocol()), dataset->convention());
  for (const PresetRun& r : runs) {
    const TrackerConfig config = load_tracker_config(r.preset, r.params);
    c.page.trackers.push_back(
        {config.name(), track_sequence(config, *c.sequence, source, dataset->convention())});
  }
  return c;
}

// The view's evaluation input of tracker k.
inline SequenceView tracker_view(const ViewCase& c, std::size_t k) {
  return SequenceView{c.sequence->name, c.sequence->ground_truth, c.page.trackers[k].tracks};
}

}  // namespace motbench::test
