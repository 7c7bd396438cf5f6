#include "core/eval/class_metrics.hpp"

#include <algorithm>
#include <vector>

namespace motbench {

namespace {

// The member `field` of every part, in order, for a metric's own combine function.
template <class T>
std::vector<T> gather(std::span<const ClassMetrics> parts, T ClassMetrics::*field) {
  std::vector<T> out;
  out.reserve(parts.size());
  for (const ClassMetrics& p : parts) out.push_back(p.*field);
  return out;
}

// The parts' sAMOTA values, when every part has one.
std::optional<std::vector<Samota>> samota_parts(std::span<const ClassMetrics> parts) {
  if (parts.empty() || !std::all_of(parts.begin(), parts.end(),
                                    [](const ClassMetrics& p) { return p.samota.has_value(); }))
    return std::nullopt;
  std::vector<Samota> out;
  out.reserve(parts.size());
  for (const ClassMetrics& p : parts) out.push_back(*p.samota);
  return out;
}

ClassMetrics combine_trackeval(std::span<const ClassMetrics> parts) {
  return ClassMetrics{combine_hota(gather(parts, &ClassMetrics::hota)),
                      combine_clear(gather(parts, &ClassMetrics::clear)),
                      combine_identity(gather(parts, &ClassMetrics::identity)),
                      combine_count(gather(parts, &ClassMetrics::count)), std::nullopt};
}

}  // namespace

ClassMetrics evaluate_class_metrics(const ClassSequenceData& data) {
  return ClassMetrics{evaluate_hota(data), evaluate_clear(data), evaluate_identity(data),
                      evaluate_count(data), std::nullopt};
}

ClassMetrics combine_class_metrics(std::span<const ClassMetrics> parts) {
  ClassMetrics out = combine_trackeval(parts);
  if (const auto samota = samota_parts(parts)) out.samota = combine_samota(*samota);
  return out;
}

ClassMetrics detection_average_class_metrics(std::span<const ClassMetrics> classes) {
  return combine_trackeval(classes);
}

ClassMetrics average_class_metrics(std::span<const ClassMetrics> classes) {
  ClassMetrics out{average_hota(gather(classes, &ClassMetrics::hota)),
                   average_clear(gather(classes, &ClassMetrics::clear)),
                   average_identity(gather(classes, &ClassMetrics::identity)),
                   combine_count(gather(classes, &ClassMetrics::count)), std::nullopt};
  if (const auto samota = samota_parts(classes)) out.samota = average_samota(*samota);
  return out;
}

}  // namespace motbench
