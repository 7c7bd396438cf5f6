#include "optim/pipeline_space.hpp"

#include <algorithm>
#include <functional>
#include <set>

#include "core/io/input_error.hpp"
#include "core/io/json_document.hpp"
#include "optim/default_pipeline_space.hpp"
#include "trackers/config/tracker_config.hpp"
#include "trackers/tracker_factory.hpp"

namespace motbench {

namespace {

void check_keys(const nlohmann::json& j, const std::set<std::string>& known,
                const std::string& source, const std::string& at) {
  for (const auto& [key, value] : j.items())
    if (!known.count(key)) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw InputError(source, at + "/" + key, key, "unknown key (expected " + list + ")");
    }
}

void parse_requires(const nlohmann::json& r, StageOption& o, const std::string& source,
                    const std::string& at) {
  if (!r.is_object()) throw InputError(source, at, "requires", "not an object");
  for (const auto& [other, names] : r.items()) {
    const auto& stages = PipelineSpace::stages();
    if (std::find(stages.begin(), stages.end(), other) == stages.end())
      throw InputError(source, at + "/" + other, other, "unknown stage");
    if (!names.is_array() || names.empty())
      throw InputError(source, at + "/" + other, other,
                       "expected a non-empty array of option names");
    for (const auto& n : names) {
      if (!n.is_string())
        throw InputError(source, at + "/" + other, other, "option names are strings");
      o.requires_options[other].push_back(n.get<std::string>());
    }
  }
}

// One option as written; `extends` receives the name of the option it derives from ("" for
// none), whose keys are merged in later (a derived option need not repeat "set").
StageOption parse_option(const nlohmann::json& j, const std::string& stage,
                         const std::string& source, const std::string& at, std::string& extends) {
  if (!j.is_object()) throw InputError(source, at, "", "an option must be a JSON object");
  check_keys(j, {"name", "extends", "set", "parameters", "requires", "description"}, source, at);
  StageOption o;
  o.stage = stage;
  if (!j.contains("name") || !j["name"].is_string() || j["name"].get<std::string>().empty())
    throw InputError(source, at, "name", "missing, or not a non-empty string");
  o.name = j["name"].get<std::string>();
  extends.clear();
  if (j.contains("extends")) {
    if (!j["extends"].is_string() || j["extends"].get<std::string>().empty())
      throw InputError(source, at + "/extends", "extends", "not a non-empty option name");
    extends = j["extends"].get<std::string>();
  }
  o.set = nlohmann::json::object();
  if ((!j.contains("set") && extends.empty()) || (j.contains("set") && !j["set"].is_object()))
    throw InputError(source, at, "set", "missing, or not an object of pipeline keys");
  if (j.contains("set")) o.set = j["set"];
  if (j.contains("parameters")) {
    if (!j["parameters"].is_array())
      throw InputError(source, at + "/parameters", "parameters", "not an array");
    for (const auto& p : j["parameters"]) o.parameters.push_back(p);
  }
  if (j.contains("requires")) parse_requires(j["requires"], o, source, at + "/requires");
  return o;
}

// What a derived option's parameter replaces: the base's parameter of the same name, or of the
// same path when it has none ("" matches nothing; ParameterSpace reports malformed ones).
std::string parameter_key(const nlohmann::json& p) {
  if (!p.is_object()) return "";
  for (const std::string key : {"name", "path"})
    if (p.contains(key)) return p[key].is_string() ? key + "=" + p[key].get<std::string>() : "";
  return "";
}

// `own` (as written) over its resolved base: "set" merge-patched onto the base's (as options
// are onto a pipeline), parameters appended or replacing the base's, and each stage `own`
// requires replacing the base's requirement on that stage.
StageOption derive(const StageOption& base, StageOption own) {
  StageOption o = base;
  o.name = std::move(own.name);
  o.set.merge_patch(own.set);
  for (nlohmann::json& p : own.parameters) {
    const std::string key = parameter_key(p);
    const auto same = std::find_if(
        o.parameters.begin(), o.parameters.end(),
        [&](const nlohmann::json& q) { return !key.empty() && parameter_key(q) == key; });
    if (same != o.parameters.end())
      *same = std::move(p);
    else
      o.parameters.push_back(std::move(p));
  }
  for (auto& [stage, names] : own.requires_options) o.requires_options[stage] = std::move(names);
  return o;
}

// The index of the option `options[k]` extends: another option of its own stage.
std::size_t base_index(const std::vector<StageOption>& options, std::size_t k,
                       const std::string& base, const std::string& source, const std::string& at) {
  const StageOption& o = options[k];
  if (base == o.name) throw InputError(source, at, "extends", "an option cannot extend itself");
  for (std::size_t i = 0; i < options.size(); ++i)
    if (options[i].stage == o.stage && options[i].name == base) return i;
  for (const StageOption& other : options)
    if (other.name == base)
      throw InputError(source, at, "extends",
                       "'" + base + "' is a " + other.stage + " option; an option extends one of " +
                           "its own stage (" + o.stage + ")");
  throw InputError(source, at, "extends", "no " + o.stage + " option named '" + base + "'");
}

// A chain of bases that comes back to an option is a cycle, reported at its first option in
// file order (not at an option that only leads into it). `none` ends a chain.
void reject_cycles(const std::vector<StageOption>& options, const std::vector<std::size_t>& base,
                   std::size_t none, const std::vector<std::string>& paths,
                   const std::string& source) {
  for (std::size_t k = 0; k < options.size(); ++k) {
    std::string chain = options[k].name;
    for (std::size_t b = base[k], steps = 0; b != none && steps < options.size();
         b = base[b], ++steps) {
      chain += " -> " + options[b].name;
      if (b == k) throw InputError(source, paths[k] + "/extends", "extends", "a cycle: " + chain);
    }
  }
}

// Replaces every derived option by its merge with its base, bases first (chains work in any
// file order).
void apply_extensions(std::vector<StageOption>& options, const std::vector<std::string>& bases,
                      const std::vector<std::string>& paths, const std::string& source) {
  const std::size_t none = options.size();
  std::vector<std::size_t> base(options.size(), none);
  for (std::size_t k = 0; k < options.size(); ++k)
    if (!bases[k].empty())
      base[k] = base_index(options, k, bases[k], source, paths[k] + "/extends");
  reject_cycles(options, base, none, paths, source);
  std::vector<bool> done(options.size(), false);
  const std::function<void(std::size_t)> resolve = [&](std::size_t k) {
    if (done[k]) return;
    done[k] = true;
    if (base[k] == none) return;
    resolve(base[k]);
    options[k] = derive(options[base[k]], std::move(options[k]));
  };
  for (std::size_t k = 0; k < options.size(); ++k) resolve(k);
}

// The space of a combination: each option's parameters with "/classes/<cls>" before its path;
// one without a name is named by its option and its path in the pipeline ("cv/prediction/...").
ParameterSpace combination_space(const std::vector<const StageOption*>& chosen,
                                 const std::string& cls, const std::string& source) {
  nlohmann::json params = nlohmann::json::array();
  for (const StageOption* o : chosen)
    for (nlohmann::json p : o->parameters) {
      const std::string path = p.value("path", "");
      if (!p.contains("name")) p["name"] = o->name + path;
      p["path"] = "/classes/" + cls + path;
      params.push_back(std::move(p));
    }
  if (params.empty()) return ParameterSpace();
  return ParameterSpace::parse({{"parameters", params}}, source);
}

// Why the chosen options cannot work together, or "" when they can.
std::string requirement_failure(const std::vector<const StageOption*>& chosen) {
  for (const StageOption* o : chosen)
    for (const auto& requirement : o->requires_options) {
      const std::string& stage = requirement.first;  // a lambda cannot capture a binding (C++20)
      const std::vector<std::string>& allowed = requirement.second;
      const auto other = std::find_if(chosen.begin(), chosen.end(),
                                      [&](const StageOption* c) { return c->stage == stage; });
      if (other == chosen.end()) continue;
      if (std::find(allowed.begin(), allowed.end(), (*other)->name) == allowed.end()) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : " or ") + a;
        return o->stage + " " + o->name + " needs " + stage + " " + list;
      }
    }
  return "";
}

}  // namespace

const std::vector<std::string>& PipelineSpace::stages() {
  static const std::vector<std::string> kStages = {"preprocessing", "prediction", "similarity",
                                                   "association",   "life",       "report"};
  return kStages;
}

PipelineSpace PipelineSpace::parse(const nlohmann::json& j, const std::string& source) {
  if (!j.is_object()) throw InputError(source, "", "", "a pipeline space must be a JSON object");
  check_keys(j, {"description", "fixed", "stages"}, source, "");
  PipelineSpace s;
  s.source_ = source;
  if (j.contains("fixed")) {
    if (!j["fixed"].is_object()) throw InputError(source, "/fixed", "fixed", "not an object");
    s.fixed_ = j["fixed"];
  }
  if (!j.contains("stages") || !j["stages"].is_object())
    throw InputError(source, "/stages", "stages", "missing, or not an object");
  std::set<std::string> known(stages().begin(), stages().end());
  check_keys(j["stages"], known, source, "/stages");
  std::vector<std::string> paths, bases;  // of each option, parallel to options_
  for (const std::string& stage : stages()) {
    const std::string at = "/stages/" + stage;
    if (!j["stages"].contains(stage) || !j["stages"][stage].is_array() ||
        j["stages"][stage].empty())
      throw InputError(source, at, stage, "missing, or not a non-empty array of options");
    const auto& list = j["stages"][stage];
    std::set<std::string> names;
    for (std::size_t i = 0; i < list.size(); ++i) {
      paths.push_back(at + "/" + std::to_string(i));
      s.options_.push_back(
          parse_option(list[i], stage, source, paths.back(), bases.emplace_back()));
      // Candidates are named, and their evaluations cached, by their options' names.
      if (!names.insert(s.options_.back().name).second)
        throw InputError(source, paths.back() + "/name", "name",
                         "duplicate " + stage + " option '" + s.options_.back().name + "'");
    }
  }
  apply_extensions(s.options_, bases, paths, source);
  // A requirement names options of another stage that exist (a typo would silently reject
  // every combination holding the option).
  for (std::size_t k = 0; k < s.options_.size(); ++k)
    for (const auto& requirement : s.options_[k].requires_options) {
      const std::string& other = requirement.first;  // a lambda cannot capture a binding (C++20)
      const std::vector<std::string>& names = requirement.second;
      const std::string at = paths[k] + "/requires/" + other;
      if (other == s.options_[k].stage)
        throw InputError(source, at, other, "an option cannot require its own stage");
      for (const std::string& n : names)
        if (std::none_of(s.options_.begin(), s.options_.end(),
                         [&](const StageOption& o) { return o.stage == other && o.name == n; }))
          throw InputError(source, at, other, "no " + other + " option named '" + n + "'");
    }
  return s;
}

PipelineSpace PipelineSpace::embedded(const std::string& params) {
  for (const EmbeddedFile& f : embedded_pipeline_space_files())
    if (f.path == params + ".json") {
      const std::string origin = "optim/pipelines/" + params + ".json";
      return parse(parse_json_document(origin, f.content), origin);
    }
  throw InputError("", "", "params",
                   "no pipeline space for parameter set '" + params +
                       "' (the search ships kitti-pointrcnn and vod-smurf)");
}

std::vector<PipelineCandidate> PipelineSpace::combinations(
    const std::string& cls, std::vector<RejectedCombination>* rejected) const {
  std::vector<std::vector<const StageOption*>> per_stage;
  for (const std::string& stage : stages()) {
    per_stage.emplace_back();
    for (const StageOption& o : options_)
      if (o.stage == stage) per_stage.back().push_back(&o);
  }
  std::vector<PipelineCandidate> out;
  std::vector<std::size_t> index(per_stage.size(), 0);
  for (;;) {
    std::vector<const StageOption*> chosen;
    std::string name;
    for (std::size_t s = 0; s < per_stage.size(); ++s) {
      chosen.push_back(per_stage[s][index[s]]);
      name += (name.empty() ? "" : "+") + chosen.back()->name;
    }
    std::string reason = requirement_failure(chosen);
    if (reason.empty()) {
      nlohmann::json pipeline = fixed_;
      for (const StageOption* o : chosen) pipeline.merge_patch(o->set);
      PipelineCandidate c;
      c.name = name;
      for (const StageOption* o : chosen) c.components[o->stage] = o->name;
      c.config = {{"name", name}, {"classes", {{cls, pipeline}}}};
      try {
        const TrackerConfig config({ConfigLayer{source_ + " (" + name + ")", c.config}});
        (void)build_tracker(config);
        c.space = combination_space(chosen, cls, source_);
        c.space.validate(c.config, name);
        out.push_back(std::move(c));
      } catch (const InputError& e) {
        reason = e.what();
      }
    }
    if (!reason.empty() && rejected) rejected->push_back({name, reason});
    std::size_t s = per_stage.size();
    while (s > 0 && ++index[s - 1] == per_stage[s - 1].size()) index[--s] = 0;
    if (s == 0) break;
  }
  return out;
}

namespace {

// A resolved configuration restricted to class `cls`, named as it is (else `name`).
nlohmann::json single_class(const nlohmann::json& resolved, const std::string& name,
                            const std::string& cls) {
  return {{"name", resolved.value("name", name)},
          {"classes", {{cls, resolved.at("classes").at(cls)}}}};
}

}  // namespace

PipelineCandidate preset_candidate(const std::string& preset, const std::string& params,
                                   const nlohmann::json& resolved, const ParameterSpace& space,
                                   const std::string& cls) {
  PipelineCandidate c;
  c.name = "preset:" + preset;
  c.components = {{"preset", preset}};
  if (!params.empty()) c.components["params"] = params;
  c.is_preset = true;
  c.config = single_class(resolved, preset, cls);
  c.space = space.for_class(cls);
  c.space.validate(c.config, "preset " + preset);
  return c;
}

PipelineCandidate given_candidate(const std::string& name, const std::string& file,
                                  const nlohmann::json& resolved, const std::string& cls) {
  PipelineCandidate c;
  c.name = "given:" + name;
  c.components = {{"given", file}};
  c.is_given = true;
  c.config = single_class(resolved, name, cls);
  return c;
}

}  // namespace motbench
