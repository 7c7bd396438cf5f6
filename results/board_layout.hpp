#pragma once
// BoardLayout: which metric fields a leaderboard table shows, named by metric and field in the
// metric registry (core/eval/metric_registry.hpp), which also says how each column is shown
// (percentages for fractions, whole numbers for counts) and which way it is better.

#include <optional>
#include <string>
#include <vector>

#include "core/eval/metric_registry.hpp"
#include "results/table.hpp"

namespace motbench {

struct BoardLayout {
  std::string name;                        // "TrackEval", "AB3DMOT"
  std::vector<const MetricField*> fields;  // in column order

  std::vector<Column> columns() const;
  // One value per column; nothing where the metric was not evaluated.
  std::vector<std::optional<double>> values(const ClassMetrics& m) const;
  // Whether the metrics hold every column's value.
  bool shows(const ClassMetrics& m) const;
};

// The standard leaderboard columns: HOTA DetA AssA LocA MOTA MOTP IDSW IDF1 (TrackEval's).
const BoardLayout& trackeval_layout();
// AB3DMOT's KITTI table: sAMOTA AMOTA AMOTP MOTA IDS FRAG (its evaluate.py, at 3D IoU 0.25).
const BoardLayout& ab3dmot_layout();

}  // namespace motbench
