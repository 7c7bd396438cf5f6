#pragma once
// The evaluator's per-unit results (ClassMetrics: HOTA, CLEAR, Identity, Count and sAMOTA's kept
// sequences) as bytes, for the results the ranks of a job send each other. The round trip is
// exact: every double keeps its bits.

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/eval/class_metrics.hpp"
#include "optim/distributed/bytes.hpp"

namespace motbench {

void put_metrics(ByteWriter& out, std::span<const ClassMetrics> metrics);
std::vector<ClassMetrics> get_metrics(ByteReader& in);

}  // namespace motbench
