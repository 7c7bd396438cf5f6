#include "core/eval/metric_registry.hpp"

#include <algorithm>

#include "core/io/ascii_case.hpp"
#include "core/io/input_error.hpp"

namespace motbench {

namespace {

// A metric's entry from its table and where ClassMetrics holds it.
template <class M>
MetricEntry entry(const MetricTable<M>& table, M ClassMetrics::*member, bool selectable = true) {
  MetricEntry e{table.name, table.description, false, selectable, {}};
  for (const FieldOf<M>& f : table.fields) {
    MetricField field{f.description,
                      table.name,
                      [member, get = f.get](const ClassMetrics& m) -> std::optional<double> {
                        return get(m.*member);
                      },
                      {}};
    if (f.set) field.set = [member, set = f.set](ClassMetrics& m, double v) { set(m.*member, v); };
    e.fields.push_back(std::move(field));
  }
  return e;
}

// An optional metric's entry: evaluated (and its fields present) only when asked for.
template <class M>
MetricEntry optional_entry(const MetricTable<M>& table, std::optional<M> ClassMetrics::*member) {
  MetricEntry e{table.name, table.description, true, true, {}};
  for (const FieldOf<M>& f : table.fields)
    e.fields.push_back({f.description,
                        table.name,
                        [member, get = f.get](const ClassMetrics& m) -> std::optional<double> {
                          if (!(m.*member)) return std::nullopt;
                          return get(*(m.*member));
                        },
                        {}});
  return e;
}

}  // namespace

std::span<const MetricEntry> metric_registry() {
  static const std::vector<MetricEntry> registry = {
      entry(hota_table(), &ClassMetrics::hota),
      entry(clear_table(), &ClassMetrics::clear),
      entry(identity_table(), &ClassMetrics::identity),
      entry(count_table(), &ClassMetrics::count, false),
      optional_entry(samota_table(), &ClassMetrics::samota),
  };
  return registry;
}

const MetricEntry* find_metric(std::string_view name) {
  const std::string wanted = to_lower_ascii(name);
  for (const MetricEntry& e : metric_registry())
    if (e.name == wanted) return &e;
  return nullptr;
}

const MetricField* find_metric_field(std::string_view metric, std::string_view field) {
  const MetricEntry* e = find_metric(metric);
  if (!e) return nullptr;
  for (const MetricField& f : e->fields)
    if (f.description.name == field) return &f;
  return nullptr;
}

const std::vector<const MetricField*>& study_fields() {
  // Built once: Scores looks fields up on every get().
  static const std::vector<const MetricField*> fields = [] {
    std::vector<const MetricField*> out;
    for (const MetricEntry& e : metric_registry())
      for (const MetricField& f : e.fields)
        if (f.description.study_score) out.push_back(&f);
    return out;
  }();
  return fields;
}

std::string selectable_metric_names(std::string_view last_separator) {
  std::vector<std::string_view> names;
  for (const MetricEntry& e : metric_registry())
    if (e.selectable) names.push_back(e.name);
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? std::string(last_separator) : std::string(", ");
    out += names[i];
  }
  return out;
}

bool reports_trackeval_metric(const EvalSettings& settings) {
  for (const std::string& name : settings.metrics)
    if (const MetricEntry* e = find_metric(name); e && !e->optional) return true;
  return false;
}

std::vector<std::string> parse_metric_list(std::string_view list, const std::string& source) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t end = std::min(list.find(',', start), list.size());
    const std::string name = to_lower_ascii(list.substr(start, end - start));
    const MetricEntry* e = find_metric(name);
    if (!e || !e->selectable)
      throw InputError(
          source, "", "metric",
          "unknown metric '" + name + "' (expected " + selectable_metric_names() + ")");
    if (std::find(out.begin(), out.end(), name) != out.end())
      throw InputError(source, "", "metric", "metric '" + name + "' listed twice");
    out.push_back(name);
    start = end + 1;
  }
  return out;
}

}  // namespace motbench
