#include "optim/default_space.hpp"

#include "core/io/input_error.hpp"
#include "core/io/json_document.hpp"
#include "trackers/config/preset_catalog.hpp"

namespace motbench {

namespace {

std::optional<std::string_view> find(const std::string& path) {
  for (const EmbeddedFile& f : embedded_space_files())
    if (f.path == path) return f.content;
  return std::nullopt;
}

ParameterSpace parse_embedded(const std::string& path, std::string_view text) {
  const std::string origin = "optim/spaces/" + path;
  return ParameterSpace::parse(parse_json_document(origin, text), origin);
}

}  // namespace

ParameterSpace embedded_space(const std::string& path) {
  const auto text = find(path);
  if (!text) throw InputError("optim/spaces/" + path, "", "space", "no such embedded space");
  return parse_embedded(path, *text);
}

std::optional<ParameterSpace> default_space(const std::string& preset, const std::string& params) {
  // A preset that extends another and ships no space of its own tunes the same numbers (a
  // preset given as a file has no lineage: its name alone is looked up).
  std::vector<std::string> lineage = preset_lineage(preset);
  if (lineage.empty()) lineage.push_back(preset);
  for (const std::string& name : lineage) {
    if (!params.empty()) {
      const std::string specific = params + "/" + name + ".json";
      if (const auto text = find(specific)) return parse_embedded(specific, *text);
    }
    const std::string own = name + ".json";
    if (const auto text = find(own)) return parse_embedded(own, *text);
  }
  return std::nullopt;
}

ParameterSpace with_offline_filter(const ParameterSpace& space, const std::string& cls,
                                   const std::string& params) {
  nlohmann::json j = space.to_json();
  if (!j.contains("parameters")) j["parameters"] = nlohmann::json::array();
  const bool logits = params == "kitti-pointrcnn";
  const double lo = logits ? -2 : 0, hi = logits ? 10 : 1;
  j["parameters"].push_back({{"name", "offline_min_mean_score"},
                             {"path", "/classes/" + cls + "/offline_filter/min_mean_score"},
                             {"type", "real"},
                             {"bounds", {lo, hi}},
                             {"absent", lo},
                             {"classes", {cls}}});
  return ParameterSpace::parse(j, space.source().empty() ? "offline filter" : space.source());
}

}  // namespace motbench
