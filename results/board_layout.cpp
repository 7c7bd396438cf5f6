#include "results/board_layout.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace motbench {

namespace {

BoardLayout layout(std::string name,
                   std::initializer_list<std::pair<std::string_view, std::string_view>> fields) {
  BoardLayout out{std::move(name), {}};
  for (const auto& [metric, field] : fields) {
    const MetricField* f = find_metric_field(metric, field);
    if (!f)
      throw std::logic_error("board layout: no field " + std::string(field) + " of metric " +
                             std::string(metric));
    out.fields.push_back(f);
  }
  return out;
}

}  // namespace

std::vector<Column> BoardLayout::columns() const {
  std::vector<Column> out;
  for (const MetricField* f : fields)
    out.push_back({std::string(f->description.shown_name()), f->description.higher_is_better,
                   f->description.kind == FieldKind::Fraction});
  return out;
}

std::vector<std::optional<double>> BoardLayout::values(const ClassMetrics& m) const {
  std::vector<std::optional<double>> out;
  for (const MetricField* f : fields) out.push_back(f->value(m));
  return out;
}

bool BoardLayout::shows(const ClassMetrics& m) const {
  const auto v = values(m);
  return std::all_of(v.begin(), v.end(), [](const auto& x) { return x.has_value(); });
}

const BoardLayout& trackeval_layout() {
  static const BoardLayout l = layout("TrackEval", {{"hota", "HOTA"},
                                                    {"hota", "DetA"},
                                                    {"hota", "AssA"},
                                                    {"hota", "LocA"},
                                                    {"clear", "MOTA"},
                                                    {"clear", "MOTP"},
                                                    {"clear", "IDSW"},
                                                    {"identity", "IDF1"}});
  return l;
}

const BoardLayout& ab3dmot_layout() {
  static const BoardLayout l = layout("AB3DMOT", {{"samota", "sAMOTA"},
                                                  {"samota", "AMOTA"},
                                                  {"samota", "AMOTP"},
                                                  {"samota", "MOTA"},
                                                  {"samota", "id_switches"},
                                                  {"samota", "fragments"}});
  return l;
}

}  // namespace motbench
