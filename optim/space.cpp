#include "optim/space.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/data/category.hpp"
#include "core/io/input_error.hpp"
#include "core/io/json_document.hpp"
#include "core/io/text_file.hpp"

namespace motbench {

namespace {

constexpr std::string_view kClassToken = "{class}";

std::string substitute_class(std::string path, const std::string& cls) {
  for (auto at = path.find(kClassToken); at != std::string::npos;
       at = path.find(kClassToken, at + cls.size()))
    path.replace(at, kClassToken.size(), cls);
  return path;
}

nlohmann::json::json_pointer pointer(const std::string& path) {
  return nlohmann::json::json_pointer(path);
}

ParameterType parse_type(const nlohmann::json& j, const std::string& source,
                         const std::string& at) {
  if (j.is_string()) {
    const auto s = j.get<std::string>();
    for (auto t : {ParameterType::Real, ParameterType::Integer, ParameterType::LogReal})
      if (s == parameter_type_name(t)) return t;
  }
  throw InputError(source, at, "type",
                   "expected \"real\", \"integer\" or \"log-real\", got " + j.dump());
}

Parameter parse_parameter(const nlohmann::json& j, const std::string& source,
                          const std::string& at) {
  if (!j.is_object()) throw InputError(source, at, "", "a parameter must be a JSON object");
  static const std::set<std::string> known = {"name",    "path",        "type",  "bounds",
                                              "classes", "description", "absent"};
  for (const auto& [key, value] : j.items())
    if (!known.count(key))
      throw InputError(
          source, at + "/" + key, key,
          "unknown key (expected name, path, type, bounds, classes, description, absent)");
  Parameter p;
  if (!j.contains("path") || !j["path"].is_string())
    throw InputError(source, at, "path", "missing, or not a string");
  p.path = j["path"].get<std::string>();
  if (p.path.empty()) throw InputError(source, at + "/path", "path", "empty JSON pointer");
  try {
    (void)pointer(substitute_class(p.path, "car"));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source, at + "/path", "path",
                     "'" + p.path + "' is not a JSON pointer (RFC 6901): " + e.what());
  }
  p.name = p.path;
  if (j.contains("name")) {
    if (!j["name"].is_string() || j["name"].get<std::string>().empty())
      throw InputError(source, at + "/name", "name", "must be a non-empty string");
    p.name = j["name"].get<std::string>();
  }
  if (!j.contains("type")) throw InputError(source, at, "type", "missing");
  p.type = parse_type(j["type"], source, at + "/type");

  const auto& b = j.contains("bounds") ? j["bounds"] : nlohmann::json();
  if (!b.is_array() || b.size() != 2 || !b[0].is_number() || !b[1].is_number())
    throw InputError(source, at + "/bounds", "bounds", "expected [lower, upper], two numbers");
  p.lower = b[0].get<double>();
  p.upper = b[1].get<double>();
  const std::string where = at + "/bounds";
  if (!std::isfinite(p.lower) || !std::isfinite(p.upper))
    throw InputError(source, where, "bounds", "bounds must be finite");
  if (!(p.lower < p.upper))
    throw InputError(source, where, "bounds",
                     fmt::format("empty bounds [{}, {}] for '{}': lower must be below upper",
                                 p.lower, p.upper, p.path));
  if (p.type == ParameterType::Integer &&
      (std::floor(p.lower) != p.lower || std::floor(p.upper) != p.upper))
    throw InputError(source, where, "bounds",
                     fmt::format("integer parameter '{}' needs integer bounds, got [{}, {}]",
                                 p.path, p.lower, p.upper));
  if (p.type == ParameterType::LogReal && p.lower <= 0)
    throw InputError(source, where, "bounds",
                     fmt::format("log-real parameter '{}' needs positive bounds, got [{}, {}]",
                                 p.path, p.lower, p.upper));
  if (j.contains("absent")) {
    if (!j["absent"].is_number() || !std::isfinite(j["absent"].get<double>()))
      throw InputError(source, at + "/absent", "absent", "must be a finite number");
    p.absent = j["absent"].get<double>();
  }
  if (j.contains("classes")) {
    const auto& c = j["classes"];
    if (!c.is_array() || c.empty())
      throw InputError(source, at + "/classes", "classes",
                       "expected a non-empty array of class names");
    for (std::size_t i = 0; i < c.size(); ++i) {
      const auto cat =
          c[i].is_string() ? parse_tracked_category(c[i].get<std::string>()) : std::nullopt;
      if (!cat)
        throw InputError(source, at + "/classes/" + std::to_string(i), "classes",
                         "unknown class " + c[i].dump() + " (expected car, pedestrian, cyclist)");
      p.classes.emplace_back(category_name(*cat));
    }
  }
  return p;
}

// "parameter 'name' of space.json", for error messages.
std::string describe(const Parameter& p, const std::string& source) {
  return "parameter '" + p.name + "' of " + (source.empty() ? "the space" : source);
}

}  // namespace

std::string_view parameter_type_name(ParameterType t) {
  switch (t) {
    case ParameterType::Real:
      return "real";
    case ParameterType::Integer:
      return "integer";
    case ParameterType::LogReal:
      return "log-real";
  }
  return "real";
}

bool Parameter::applies_to(const std::string& cls) const {
  return classes.empty() || std::find(classes.begin(), classes.end(), cls) != classes.end();
}

double Parameter::from_unit(double u) const {
  u = std::clamp(u, 0.0, 1.0);
  switch (type) {
    case ParameterType::Real:
      return std::clamp(lower + u * (upper - lower), lower, upper);
    case ParameterType::LogReal:  // the bounds themselves exactly, not exp(log(bound))
      if (u == 0 || u == 1) return u == 0 ? lower : upper;
      return std::clamp(std::exp(std::log(lower) + u * (std::log(upper) - std::log(lower))), lower,
                        upper);
    case ParameterType::Integer: {
      const double bins = upper - lower + 1;
      return lower + std::min(std::floor(u * bins), bins - 1);
    }
  }
  return lower;
}

double Parameter::to_unit(double value) const {
  value = std::clamp(value, lower, upper);
  switch (type) {
    case ParameterType::Real:
      return (value - lower) / (upper - lower);
    case ParameterType::LogReal:
      return (std::log(value) - std::log(lower)) / (std::log(upper) - std::log(lower));
    case ParameterType::Integer:
      return (std::round(value) - lower + 0.5) / (upper - lower + 1);
  }
  return 0;
}

ParameterSpace ParameterSpace::parse(const nlohmann::json& j, const std::string& source) {
  if (!j.is_object()) throw InputError(source, "", "", "a parameter space must be a JSON object");
  for (const auto& [key, value] : j.items())
    if (key != "preset" && key != "parameters" && key != "description")
      throw InputError(source, "/" + key, key,
                       "unknown key (expected preset, description, parameters)");
  ParameterSpace s;
  s.source_ = source;
  if (j.contains("preset")) {
    if (!j["preset"].is_string()) throw InputError(source, "/preset", "preset", "not a string");
    s.preset_ = j["preset"].get<std::string>();
  }
  if (!j.contains("parameters") || !j["parameters"].is_array() || j["parameters"].empty())
    throw InputError(source, "/parameters", "parameters", "missing, or not a non-empty array");
  const auto& list = j["parameters"];
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = "/parameters/" + std::to_string(i);
    Parameter p = parse_parameter(list[i], source, at);
    for (const auto& q : s.parameters_) {
      const bool share_a_class = p.classes.empty() || q.classes.empty() ||
                                 std::any_of(p.classes.begin(), p.classes.end(),
                                             [&](const auto& c) { return q.applies_to(c); });
      if (share_a_class && (q.name == p.name || q.path == p.path))
        throw InputError(source, at, q.name == p.name ? "name" : "path",
                         "'" + (q.name == p.name ? p.name : p.path) +
                             "' is already used by an earlier parameter of the same class");
    }
    s.parameters_.push_back(std::move(p));
  }
  return s;
}

ParameterSpace ParameterSpace::load(const std::string& path) {
  return parse(parse_json_document(path, read_text_file(path)), path);
}

ParameterSpace ParameterSpace::for_class(const std::string& cls) const {
  ParameterSpace s;
  s.source_ = source_;
  s.preset_ = preset_;
  for (const auto& p : parameters_) {
    if (!p.applies_to(cls)) continue;
    Parameter q = p;
    q.path = substitute_class(p.path, cls);
    q.classes = {cls};
    s.parameters_.push_back(std::move(q));
  }
  return s;
}

void ParameterSpace::validate(const nlohmann::json& config, const std::string& config_name) const {
  for (const auto& p : parameters_) {
    const auto ptr = pointer(p.path);
    if (!config.contains(ptr) && p.absent) continue;
    if (!config.contains(ptr))
      throw InputError(config_name, p.path, p.name,
                       "unknown path in the tracker configuration (" + describe(p, source_) + ")");
    const auto& v = config[ptr];
    const bool ok = p.type == ParameterType::Integer ? v.is_number_integer() : v.is_number();
    if (!ok)
      throw InputError(config_name, p.path, p.name,
                       "type mismatch: " + describe(p, source_) + " is " +
                           std::string(parameter_type_name(p.type)) +
                           " but the configuration holds " + v.dump());
  }
}

std::vector<double> ParameterSpace::read(const nlohmann::json& config) const {
  validate(config, "configuration");
  std::vector<double> values;
  for (const auto& p : parameters_) {
    const auto ptr = pointer(p.path);
    values.push_back(config.contains(ptr) ? config[ptr].get<double>() : *p.absent);
  }
  return values;
}

nlohmann::json ParameterSpace::apply(nlohmann::json config, std::span<const double> values) const {
  for (std::size_t i = 0; i < parameters_.size(); ++i) {
    const auto ptr = pointer(parameters_[i].path);
    if (parameters_[i].type == ParameterType::Integer)
      config[ptr] = static_cast<long long>(std::llround(values[i]));
    else
      config[ptr] = values[i];
  }
  return config;
}

std::vector<double> ParameterSpace::from_unit(std::span<const double> unit) const {
  std::vector<double> v(parameters_.size());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = parameters_[i].from_unit(unit[i]);
  return v;
}

std::vector<double> ParameterSpace::to_unit(std::span<const double> values) const {
  std::vector<double> u(parameters_.size());
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = parameters_[i].to_unit(values[i]);
  return u;
}

nlohmann::json ParameterSpace::to_json() const {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& p : parameters_) {
    nlohmann::json j = {{"name", p.name},
                        {"path", p.path},
                        {"type", parameter_type_name(p.type)},
                        {"bounds", {p.lower, p.upper}}};
    if (!p.classes.empty()) j["classes"] = p.classes;
    if (p.absent) j["absent"] = *p.absent;
    list.push_back(std::move(j));
  }
  nlohmann::json j = {{"parameters", std::move(list)}};
  if (!preset_.empty()) j["preset"] = preset_;
  return j;
}

}  // namespace motbench
