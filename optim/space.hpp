#pragma once
// ParameterSpace: the tracker settings a study may change — each a JSON pointer (RFC 6901) into
// the tracker configuration, with bounds, a type and the classes it applies to — and how a
// point of the space is mapped to the unit cube the optimisers search and applied to a config.

#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace motbench {

enum class ParameterType { Real, Integer, LogReal };

// "real", "integer", "log-real".
std::string_view parameter_type_name(ParameterType t);

struct Parameter {
  std::string name;
  // JSON pointer into the configuration; the token "{class}" stands for the class name.
  std::string path;
  ParameterType type = ParameterType::Real;
  double lower = 0, upper = 1;
  std::vector<std::string> classes;  // lower-case class names; empty: every class
  // The value that stands for the path when the configuration lacks it (the component's own
  // default, e.g. no report threshold); the path is then created when a value is applied.
  std::optional<double> absent;

  bool applies_to(const std::string& cls) const;
  // Unit coordinate in [0, 1] -> value: linear, logarithmic, or one equal-width bin per
  // integer (so every integer in the bounds is reached from an interval of the same size).
  double from_unit(double u) const;
  // Inverse of from_unit (a bin's centre for integers); values outside the bounds are clamped.
  double to_unit(double value) const;
};

class ParameterSpace {
 public:
  ParameterSpace() = default;
  // `source` names the file in errors. Throws InputError naming the JSON path in the space file
  // for a missing field, an unknown key, empty or non-finite bounds, a bad type or class.
  static ParameterSpace parse(const nlohmann::json& j, const std::string& source);
  static ParameterSpace load(const std::string& path);

  const std::vector<Parameter>& parameters() const { return parameters_; }
  std::size_t size() const { return parameters_.size(); }
  const std::string& source() const { return source_; }
  const std::string& preset() const { return preset_; }  // the preset it was written for, or ""

  // The parameters that apply to `cls`, with "{class}" replaced by `cls` in their paths.
  ParameterSpace for_class(const std::string& cls) const;

  // Checks every path against `config` (named `config_name` in errors): the path must exist
  // and hold a number, an integer for integer parameters. Throws InputError naming the
  // parameter's path in the configuration.
  void validate(const nlohmann::json& config, const std::string& config_name) const;
  // The current values of the parameters in `config` (validated first).
  std::vector<double> read(const nlohmann::json& config) const;
  // `config` with the values written at the parameters' paths (integers as JSON integers).
  nlohmann::json apply(nlohmann::json config, std::span<const double> values) const;

  std::vector<double> from_unit(std::span<const double> unit) const;
  std::vector<double> to_unit(std::span<const double> values) const;

  nlohmann::json to_json() const;

 private:
  std::string source_, preset_;
  std::vector<Parameter> parameters_;
};

}  // namespace motbench
