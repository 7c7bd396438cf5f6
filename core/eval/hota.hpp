#pragma once
// Hota: TrackEval's HOTA family for one class — per threshold alpha = 0.05 … 0.95 the detection,
// association and localisation scores — for one sequence, and combined over sequences or classes
// exactly as TrackEval combines them. A plain value: all fields, nothing hidden.

#include <array>
#include <span>

#include "core/eval/class_sequence_data.hpp"
#include "core/eval/metric_field.hpp"

namespace motbench {

inline constexpr int kNumAlphas = 19;
using AlphaArray = std::array<double, kNumAlphas>;

// alpha_k = 0.05 + k * 0.05, as numpy.arange(0.05, 0.99, 0.05) computes it.
double hota_alpha(int k);

struct Hota {
  AlphaArray tp{}, fn{}, fp{};  // HOTA_TP, HOTA_FN, HOTA_FP
  AlphaArray hota{}, det_a{}, ass_a{}, det_re{}, det_pr{}, ass_re{}, ass_pr{}, loc_a{}, owta{};
  double hota0 = 0, loc_a0 = 0, hota_loc_a0 = 0;  // HOTA(0), LocA(0), HOTALocA(0)
};

Hota evaluate_hota(const ClassSequenceData& data);
// Over sequences (or, the same, detection-averaged over classes).
Hota combine_hota(std::span<const Hota> parts);
// Class average: the mean of each score over classes; the counts are summed.
Hota average_hota(std::span<const Hota> classes);

// np.mean of a curve, summed pairwise the way numpy sums, so summaries match to the last bit.
double curve_mean(const AlphaArray& values);

// Its summary fields, with TrackEval's names, in the order of its output: the means over alpha,
// the values at alpha 0.5 (NAME_05) and HOTA(0), LocA(0), HOTALocA(0).
MetricTable<Hota> hota_table();

// The per-alpha curves ("curves" in the JSON), in the order of the reference files; OWTA's is
// extra (the state needs it).
struct HotaCurve {
  const char* name;
  AlphaArray Hota::*member;
};
std::span<const HotaCurve> hota_curves();

}  // namespace motbench
