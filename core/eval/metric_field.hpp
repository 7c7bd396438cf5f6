#pragma once
// MetricField: how a metric describes one of its summary fields, the way TrackEval's metric
// classes list theirs (clear.py's integer_fields / float_fields / summary_fields): its name,
// whether it is a count, a fraction or another real number, how sequences combine into it, whether
// higher is better, whether a study may maximise it, and one line of description. Each metric's own
// file holds the table of its fields (MetricTable); core/eval/metric_registry.hpp lists the
// metrics. The JSON output, the tables' columns, `tune --metric` and the help texts are derived
// from them.

#include <span>
#include <string_view>
#include <type_traits>
#include <utility>

namespace motbench {

enum class FieldKind {
  Count,     // a whole number (written as an integer; shown as one)
  Fraction,  // a score in [0, 1] or below (written as is; shown as a percentage)
  Real,      // another real number: a sum, a rate, a score threshold
};

// How the field of several sequences is obtained from theirs.
enum class Combination {
  Summed,        // the sum of the sequences' values
  FromTotals,    // recomputed from the summed counts (TrackEval's combine_sequences)
  PerAlpha,      // recomputed per alpha from the summed counts, then read off (HOTA)
  AllSequences,  // recomputed from every sequence's kept boxes (AB3DMOT's threshold passes)
};

struct FieldDescription {
  std::string_view name;  // as written in the JSON and shown in tables ("MOTA", "IDSW")
  FieldKind kind = FieldKind::Fraction;
  Combination combination = Combination::FromTotals;
  bool higher_is_better = true;
  bool study_score = false;  // reported in a study's scores; a choice of `tune --metric`
  std::string_view description;
  std::string_view label = {};  // column header when it differs from the name ("IDS")

  std::string_view shown_name() const { return label.empty() ? name : label; }
};

// A field of metric M: its description, how to read it and, for a stored field, how to write it
// back (nullptr for a field derived from others, e.g. a mean over alpha).
template <class M>
struct FieldOf {
  FieldDescription description;
  double (*get)(const M&) = nullptr;
  void (*set)(M&, double) = nullptr;
};

// A field held in a member of M (read and written through it).
template <class M, auto Member>
constexpr FieldOf<M> stored_field(FieldDescription d) {
  using T = std::remove_cvref_t<decltype(std::declval<const M&>().*Member)>;
  return {d, [](const M& m) { return static_cast<double>(m.*Member); },
          [](M& m, double v) { m.*Member = static_cast<T>(v); }};
}

// One metric's self-description: its name (as `--metrics` spells it), one line saying what it
// is, and its summary fields in output order.
template <class M>
struct MetricTable {
  std::string_view name;
  std::string_view description;
  std::span<const FieldOf<M>> fields;
};

}  // namespace motbench
