#pragma once
// PipelineSpace: the choices of a pipeline search — per stage (preprocessing, prediction,
// similarity, association, life, report) the components it may take, each with its settings and
// the numeric parameters that come with it — and the candidates it spans for one class: every
// preset's own configuration (with its space) and every combination of one option per stage
// that can work (combinations that cannot are rejected, with the reason, before evaluation).

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "optim/space.hpp"

namespace motbench {

// One component of one stage: the pipeline keys it sets and its numeric parameters (paths from
// the class's pipeline root, e.g. "/life/min_hits").
struct StageOption {
  std::string stage, name;
  nlohmann::json set;                      // object merged into the class's pipeline
  std::vector<nlohmann::json> parameters;  // space parameters, paths relative to the pipeline
  // Other stages' options this one needs: stage -> allowed option names.
  std::map<std::string, std::vector<std::string>> requires_options;
};

// One point of departure of the search: a tracker configuration for one class and the space of
// its numbers.
struct PipelineCandidate {
  std::string name;                               // "preset:castrack", "cv+giou_3d+..."
  std::map<std::string, std::string> components;  // stage -> option (or "preset" -> name)
  nlohmann::json config;                          // resolved form, this class only
  ParameterSpace space;                           // paths resolved for the class
  bool is_preset = false;
  // A complete configuration the user gives (tune --candidates), e.g. another study's
  // tracker.json: evaluated as it is (no space), so nothing in it is fitted to this search's
  // training sequences — the selection rule ranks it as simple as a preset as shipped.
  bool is_given = false;
};

struct RejectedCombination {
  std::string name, reason;
};

class PipelineSpace {
 public:
  // The stages, in the order a candidate's name lists them.
  static const std::vector<std::string>& stages();

  // `source` names the file in errors (InputError naming the JSON path): unknown keys, a
  // missing stage, two options of one stage with the same name, a requirement naming an
  // unknown stage, the option's own stage or no option of that stage, an "extends" naming the
  // option itself, no option of its stage (or one of another stage) or closing a cycle.
  // A derived option ({"name", "extends": base, ...}) is stored merged with its base: the
  // base's "set" merge-patched (RFC 7386) with its own, the base's parameters with its own
  // appended (one with the name, or without a name the path, of a base parameter replaces it
  // in place), the base's requirements with those on the stages it names replaced.
  static PipelineSpace parse(const nlohmann::json& j, const std::string& source);
  // The embedded space of a parameter set ("kitti-pointrcnn", "vod-smurf"); InputError when
  // there is none.
  static PipelineSpace embedded(const std::string& params);

  const std::string& source() const { return source_; }
  const std::vector<StageOption>& options() const { return options_; }
  const nlohmann::json& fixed() const { return fixed_; }

  // Every combination for class `cls` (in a fixed order: stages' options in file order) that
  // builds into a tracker and satisfies every option's requirements; the others in `rejected`.
  std::vector<PipelineCandidate> combinations(const std::string& cls,
                                              std::vector<RejectedCombination>* rejected) const;

 private:
  std::string source_;
  std::vector<StageOption> options_;
  nlohmann::json fixed_ = nlohmann::json::object();  // pipeline keys every combination gets
};

// A preset (with its parameter set and space) as a candidate for class `cls`: its resolved
// configuration restricted to that class.
PipelineCandidate preset_candidate(const std::string& preset, const std::string& params,
                                   const nlohmann::json& resolved, const ParameterSpace& space,
                                   const std::string& cls);

// A given configuration (tune --candidates) as a candidate "given:<name>" for class `cls`:
// `resolved` restricted to that class, with no numbers to search.
PipelineCandidate given_candidate(const std::string& name, const std::string& file,
                                  const nlohmann::json& resolved, const std::string& cls);

}  // namespace motbench
