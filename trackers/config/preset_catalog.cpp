#include "trackers/config/preset_catalog.hpp"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "trackers/config/embedded_files.hpp"

namespace motbench {

namespace {

constexpr std::string_view kPresets = "presets/";
constexpr std::string_view kParams = "params/";
constexpr std::string_view kJson = ".json";

std::string_view strip(std::string_view path, std::string_view prefix) {
  path.remove_prefix(prefix.size());
  path.remove_suffix(kJson.size());
  return path;
}

std::optional<std::string_view> find(const std::string& path) {
  for (const EmbeddedFile& f : embedded_catalog_files())
    if (f.path == path) return f.content;
  return std::nullopt;
}

}  // namespace

std::vector<std::string> preset_names() {
  std::vector<std::string> out;
  for (const EmbeddedFile& f : embedded_catalog_files())
    if (f.path.starts_with(kPresets)) out.emplace_back(strip(f.path, kPresets));
  // By name, not by file name ("ab3dmot" before "ab3dmot-all", whose file sorts first).
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> params_names() {
  std::vector<std::string> out;
  for (const EmbeddedFile& f : embedded_catalog_files()) {
    if (!f.path.starts_with(kParams)) continue;
    std::string_view rest = f.path.substr(kParams.size());
    const std::string set(rest.substr(0, rest.find('/')));
    if (out.empty() || out.back() != set) out.push_back(set);
  }
  return out;
}

std::optional<std::string_view> preset_json(std::string_view preset) {
  return find(std::string(kPresets) + std::string(preset) + std::string(kJson));
}

std::optional<std::string_view> params_json(std::string_view params, std::string_view preset) {
  return find(std::string(kParams) + std::string(params) + "/" + std::string(preset) +
              std::string(kJson));
}

std::optional<std::string> extended_preset(std::string_view preset) {
  const auto text = preset_json(preset);
  if (!text) return std::nullopt;
  const nlohmann::json j = nlohmann::json::parse(*text);
  if (!j.contains("extends") || !j["extends"].is_string()) return std::nullopt;
  return j["extends"].get<std::string>();
}

std::vector<std::string> preset_lineage(std::string_view preset) {
  std::vector<std::string> out;
  if (!preset_json(preset)) return out;
  for (std::optional<std::string> name(preset);
       name && std::find(out.begin(), out.end(), *name) == out.end(); name = extended_preset(*name))
    out.push_back(*name);
  return out;
}

bool has_params(std::string_view params, std::string_view preset) {
  const std::vector<std::string> lineage = preset_lineage(preset);
  return std::any_of(lineage.begin(), lineage.end(),
                     [&](const std::string& p) { return params_json(params, p).has_value(); });
}

}  // namespace motbench
