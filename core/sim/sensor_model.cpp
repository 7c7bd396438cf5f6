#include "core/sim/sensor_model.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/io/input_error.hpp"
#include "core/io/json_document.hpp"
#include "core/io/text_file.hpp"
#include "core/sim/embedded_sensor_files.hpp"

namespace motbench::sim {

double ClassSensorModel::detection_probability_at(double range) const {
  const auto& t = detection_probability;
  if (t.empty()) return 1.0;
  if (range <= t.front().first) return t.front().second;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (range <= t[i].first) {
      const double f = (range - t[i - 1].first) / (t[i].first - t[i - 1].first);
      return t[i - 1].second + f * (t[i].second - t[i - 1].second);
    }
  }
  return t.back().second;
}

double quantile_at(const std::vector<double>& quantiles, double u) {
  const double x = std::clamp(u, 0.0, 1.0) * double(quantiles.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(x), quantiles.size() - 2);
  return quantiles[i] + (x - double(i)) * (quantiles[i + 1] - quantiles[i]);
}

const std::vector<double>& ScoreDistribution::quantiles_at(double range) const {
  if (by_range.empty()) return quantiles;
  for (const RangeBin& b : by_range)
    if (range <= b.max_range) return b.quantiles;
  return by_range.back().quantiles;
}

const ClassSensorModel* SensorModel::for_category(Category c) const {
  switch (c) {
    case Category::Car:
      return &car;
    case Category::Pedestrian:
      return &pedestrian;
    case Category::Cyclist:
      return &cyclist;
    default:
      return nullptr;
  }
}

ClassSensorModel* SensorModel::for_category(Category c) {
  return const_cast<ClassSensorModel*>(std::as_const(*this).for_category(c));
}

namespace {

// ---- JSON reading -------------------------------------------------------------------------

// A JSON object being read: knows its path for error messages and rejects unknown keys.
class Reader {
 public:
  Reader(const nlohmann::json& j, std::string file, std::string path)
      : j_(j), file_(std::move(file)), path_(std::move(path)) {
    if (!j_.is_object())  // named by its own key: "/classes/car", field "car"
      throw InputError(file_, path_.empty() ? "/" : path_, path_.substr(path_.rfind('/') + 1),
                       "must be a JSON object");
  }

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(file_, key.empty() ? path_ : path_ + "/" + key, key, what);
  }

  // Throws for keys not in `known`.
  void only(std::initializer_list<const char*> known) const {
    for (const auto& item : j_.items()) {
      const std::string& key = item.key();  // clang 14 cannot capture a structured binding
      if (std::none_of(known.begin(), known.end(), [&](const char* k) { return key == k; }))
        fail(key, "unknown key");
    }
  }

  bool has(const char* key) const { return j_.contains(key); }
  Reader child(const char* key) const { return Reader(j_.at(key), file_, path_ + "/" + key); }
  // Element i of the array at `key`.
  Reader element(const char* key, std::size_t i) const {
    return Reader(j_.at(key).at(i), file_, fmt::format("{}/{}/{}", path_, key, i));
  }
  const nlohmann::json& raw(const char* key) const { return j_.at(key); }

  void number(const char* key, double& out, double lo, double hi) const {
    if (!has(key)) return;
    const auto& v = j_.at(key);
    if (!v.is_number()) fail(key, "must be a number");
    const double x = v.get<double>();
    if (!(x >= lo && x <= hi)) fail(key, fmt::format("must be in [{}, {}], got {}", lo, hi, x));
    out = x;
  }

  template <std::size_t N>
  void numbers(const char* key, std::array<double, N>& out, double lo, double hi) const {
    if (!has(key)) return;
    const auto& v = j_.at(key);
    if (!v.is_array() || v.size() != N) fail(key, fmt::format("must be an array of {} numbers", N));
    for (std::size_t i = 0; i < N; ++i) {
      if (!v[i].is_number()) fail(key, fmt::format("element {} must be a number", i));
      const double x = v[i].get<double>();
      if (!(x >= lo && x <= hi))
        fail(key, fmt::format("element {} must be in [{}, {}]", i, lo, hi));
      out[i] = x;
    }
  }

  void text(const char* key, std::string& out) const {
    if (!has(key)) return;
    if (!j_.at(key).is_string()) fail(key, "must be a string");
    out = j_.at(key).get<std::string>();
  }

 private:
  const nlohmann::json& j_;
  std::string file_, path_;
};

constexpr double kHuge = 1e9;

// A quantile table: at least two non-decreasing numbers, none below `lo`.
std::vector<double> read_quantiles(const Reader& r, const char* key, double lo) {
  const auto& v = r.raw(key);
  if (!v.is_array() || v.size() < 2) r.fail(key, "must be an array of at least 2 numbers");
  std::vector<double> q;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string where = fmt::format("{}/{}", key, i);
    if (!v[i].is_number()) r.fail(where, "must be a number");
    const double x = v[i].get<double>();
    if (!(x >= lo && x <= kHuge)) r.fail(where, fmt::format("must be in [{}, {}]", lo, kHuge));
    if (!q.empty() && x < q.back()) r.fail(where, "quantiles must not decrease");
    q.push_back(x);
  }
  return q;
}

std::vector<ScoreDistribution::RangeBin> read_range_bins(const Reader& r) {
  const auto& v = r.raw("by_range");
  if (!v.is_array() || v.empty()) r.fail("by_range", "must be a non-empty array of range bins");
  std::vector<ScoreDistribution::RangeBin> bins;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Reader b = r.element("by_range", i);
    b.only({"max_range", "quantiles"});
    ScoreDistribution::RangeBin bin;
    b.number("max_range", bin.max_range, 0, kHuge);
    if (!bins.empty() && !(bin.max_range > bins.back().max_range))
      b.fail("max_range", "must increase from bin to bin");
    bin.quantiles = read_quantiles(b, "quantiles", -kHuge);
    bins.push_back(std::move(bin));
  }
  return bins;
}

ScoreDistribution read_score(const Reader& r) {
  r.only({"mean", "sigma", "min", "max", "quantiles", "by_range"});
  ScoreDistribution s;
  r.number("mean", s.mean, -kHuge, kHuge);
  r.number("sigma", s.sigma, 0, kHuge);
  r.number("min", s.min, -kHuge, kHuge);
  r.number("max", s.max, -kHuge, kHuge);
  if (s.min > s.max) r.fail("min", "must not exceed max");
  if (r.has("quantiles")) s.quantiles = read_quantiles(r, "quantiles", -kHuge);
  if (r.has("by_range")) s.by_range = read_range_bins(r);
  return s;
}

std::vector<std::pair<double, double>> read_probability_table(const Reader& r, const char* key) {
  const auto& v = r.raw(key);
  if (!v.is_array() || v.empty()) r.fail(key, "must be a non-empty array of [range, probability]");
  std::vector<std::pair<double, double>> table;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const auto& e = v[i];
    const std::string where = fmt::format("{}/{}", key, i);
    if (!e.is_array() || e.size() != 2 || !e[0].is_number() || !e[1].is_number())
      r.fail(where, "must be [range, probability]");
    const double range = e[0].get<double>(), p = e[1].get<double>();
    if (!(p >= 0 && p <= 1)) r.fail(where, "probability must be in [0, 1]");
    if (!(range >= 0) || (!table.empty() && !(range > table.back().first)))
      r.fail(where, "ranges must be >= 0 and increasing");
    table.emplace_back(range, p);
  }
  return table;
}

FalsePositiveModel read_false_positives(const Reader& r) {
  r.only({"rate", "mean_lifetime", "near_object_fraction", "near_object_distance", "box_size",
          "near_detected_fraction", "near_follow_fraction", "objects_per_frame"});
  FalsePositiveModel f;
  r.number("rate", f.rate, 0, 1000);
  r.number("mean_lifetime", f.mean_lifetime, 1, kHuge);
  r.number("near_object_fraction", f.near_object_fraction, 0, 1);
  r.numbers("near_object_distance", f.near_object_distance, 0, 1000);
  if (f.near_object_distance[0] > f.near_object_distance[1])
    r.fail("near_object_distance", "must be [min, max] with min <= max");
  r.numbers("box_size", f.box_size, 0.01, 100);
  r.number("near_detected_fraction", f.near_detected_fraction, 0, 1);
  r.number("near_follow_fraction", f.near_follow_fraction, 0, 1);
  r.number("objects_per_frame", f.objects_per_frame, 0, 1e6);
  return f;
}

FalseDopplerModel read_false_doppler(const Reader& r) {
  r.only({"empty_fraction", "mean_points", "static_sigma", "moving_fraction", "moving_sigma"});
  FalseDopplerModel m;
  r.number("empty_fraction", m.empty_fraction, 0, 1);
  r.number("mean_points", m.mean_points, 1, 10000);
  r.number("static_sigma", m.static_sigma, 0, 100);
  r.number("moving_fraction", m.moving_fraction, 0, 1);
  r.number("moving_sigma", m.moving_sigma, 0, 100);
  return m;
}

DopplerModel read_doppler(const Reader& r) {
  r.only({"sigma", "mean_points", "mean_rcs", "rcs_sigma", "empty_fraction", "false_boxes"});
  DopplerModel m;
  r.number("sigma", m.sigma, 0, 100);
  r.number("mean_points", m.mean_points, 1, 10000);
  r.number("mean_rcs", m.mean_rcs, -kHuge, kHuge);
  r.number("rcs_sigma", m.rcs_sigma, 0, kHuge);
  r.number("empty_fraction", m.empty_fraction, 0, 1);
  if (r.has("false_boxes")) m.false_boxes = read_false_doppler(r.child("false_boxes"));
  return m;
}

ClassSensorModel read_class(const Reader& r) {
  r.only({"detection_probability", "mean_miss_burst", "position_sigma", "size_sigma", "yaw_sigma",
          "yaw_flip_probability", "true_score", "false_score", "false_positives", "velocity_sigma",
          "doppler", "detectability_sigma", "position_error_correlation",
          "score_detectability_correlation"});
  ClassSensorModel c;
  if (r.has("detection_probability"))
    c.detection_probability = read_probability_table(r, "detection_probability");
  r.number("mean_miss_burst", c.mean_miss_burst, 1, kHuge);
  r.numbers("position_sigma", c.position_sigma, 0, 100);
  r.numbers("size_sigma", c.size_sigma, 0, 100);
  r.number("yaw_sigma", c.yaw_sigma, 0, 10);
  r.number("yaw_flip_probability", c.yaw_flip_probability, 0, 1);
  if (r.has("true_score")) c.true_score = read_score(r.child("true_score"));
  if (r.has("false_score")) c.false_score = read_score(r.child("false_score"));
  if (r.has("false_positives"))
    c.false_positives = read_false_positives(r.child("false_positives"));
  if (r.has("velocity_sigma")) {
    double s = 0;
    r.number("velocity_sigma", s, 0, 100);
    c.velocity_sigma = s;
  }
  r.number("detectability_sigma", c.detectability_sigma, 0, 10);
  r.number("position_error_correlation", c.position_error_correlation, 0, 0.999);
  r.number("score_detectability_correlation", c.score_detectability_correlation, 0, 1);
  if (r.has("doppler")) c.doppler = read_doppler(r.child("doppler"));
  return c;
}

// ---- JSON writing -------------------------------------------------------------------------

nlohmann::json score_json(const ScoreDistribution& s) {
  nlohmann::json j{{"mean", s.mean}, {"sigma", s.sigma}, {"min", s.min}, {"max", s.max}};
  if (!s.quantiles.empty()) j["quantiles"] = s.quantiles;
  for (const auto& b : s.by_range)
    j["by_range"].push_back({{"max_range", b.max_range}, {"quantiles", b.quantiles}});
  return j;
}

nlohmann::json doppler_json(const DopplerModel& m) {
  nlohmann::json j = {{"sigma", m.sigma},
                      {"mean_points", m.mean_points},
                      {"mean_rcs", m.mean_rcs},
                      {"rcs_sigma", m.rcs_sigma}};
  if (m.empty_fraction > 0) j["empty_fraction"] = m.empty_fraction;
  if (const auto& f = m.false_boxes)
    j["false_boxes"] = {{"empty_fraction", f->empty_fraction},
                        {"mean_points", f->mean_points},
                        {"static_sigma", f->static_sigma},
                        {"moving_fraction", f->moving_fraction},
                        {"moving_sigma", f->moving_sigma}};
  return j;
}

nlohmann::json class_json(const ClassSensorModel& c) {
  nlohmann::json table = nlohmann::json::array();
  for (const auto& [range, p] : c.detection_probability) table.push_back({range, p});
  const FalsePositiveModel& f = c.false_positives;
  nlohmann::json j = {
      {"detection_probability", table},
      {"mean_miss_burst", c.mean_miss_burst},
      {"position_sigma", c.position_sigma},
      {"size_sigma", c.size_sigma},
      {"yaw_sigma", c.yaw_sigma},
      {"yaw_flip_probability", c.yaw_flip_probability},
      {"true_score", score_json(c.true_score)},
      {"false_score", score_json(c.false_score)},
      {"false_positives",
       {{"rate", f.rate},
        {"mean_lifetime", f.mean_lifetime},
        {"near_object_fraction", f.near_object_fraction},
        {"near_object_distance", f.near_object_distance},
        {"box_size", f.box_size}}},
  };
  if (f.near_detected_fraction > 0)
    j["false_positives"]["near_detected_fraction"] = f.near_detected_fraction;
  if (f.near_follow_fraction > 0)
    j["false_positives"]["near_follow_fraction"] = f.near_follow_fraction;
  if (f.objects_per_frame > 0) j["false_positives"]["objects_per_frame"] = f.objects_per_frame;
  if (c.velocity_sigma) j["velocity_sigma"] = *c.velocity_sigma;
  // Written only when on, so that a model without them writes the JSON it always did.
  if (c.detectability_sigma > 0) j["detectability_sigma"] = c.detectability_sigma;
  if (c.position_error_correlation > 0)
    j["position_error_correlation"] = c.position_error_correlation;
  if (c.score_detectability_correlation > 0)
    j["score_detectability_correlation"] = c.score_detectability_correlation;
  if (c.doppler) j["doppler"] = doppler_json(*c.doppler);
  return j;
}

}  // namespace

std::vector<std::string> sensor_model_preset_names() {
  std::vector<std::string> names;
  for (const EmbeddedFile& f : embedded_sensor_files())
    names.push_back(std::filesystem::path(f.path).stem().string());
  return names;
}

ScoreUnits score_units_of(const SensorModel& model) {
  if (model.score_units != ScoreUnits::Unknown) return model.score_units;
  for (const ClassSensorModel* c : {&model.car, &model.pedestrian, &model.cyclist})
    for (const ScoreDistribution* d : {&c->true_score, &c->false_score})
      if (d->min < 0 || d->max > 1) return ScoreUnits::Unknown;
  return ScoreUnits::Probabilities;
}

SensorModel sensor_model_preset(const std::string& name) {
  for (const EmbeddedFile& f : embedded_sensor_files())
    if (f.path == name + ".json") {
      const std::string origin = "core/sim/sensors/" + name + ".json";
      return sensor_model_from_json(parse_json_document(origin, f.content), origin);
    }
  throw InputError("", "", "sensor",
                   fmt::format("unknown sensor preset '{}' ({})", name,
                               fmt::join(sensor_model_preset_names(), ", ")));
}

SensorModel sensor_model_from_json(const nlohmann::json& j, const std::string& file) {
  const Reader r(j, file, "");
  r.only({"name", "description", "score_units", "max_range", "half_field_of_view", "classes",
          "fitted_on"});
  SensorModel m;
  r.text("name", m.name);
  r.text("description", m.description);
  if (r.has("score_units")) {
    std::string units;
    r.text("score_units", units);
    const auto parsed = parse_score_units(units);
    if (!parsed) r.fail("score_units", fmt::format("'{}' is not probabilities or logits", units));
    m.score_units = *parsed;
  }
  r.number("max_range", m.max_range, 1, 10000);
  r.number("half_field_of_view", m.half_field_of_view, 1, 180);
  if (r.has("fitted_on")) {
    const Reader on = r.child("fitted_on");
    on.only({"dataset", "detections"});
    FittedOn f;
    on.text("dataset", f.dataset);
    on.text("detections", f.detections);
    if (f.dataset.empty() || f.detections.empty())
      r.fail("fitted_on", "needs a non-empty \"dataset\" and \"detections\"");
    m.fitted_on = f;
  }
  if (r.has("classes")) {
    const Reader classes = r.child("classes");
    classes.only({"car", "pedestrian", "cyclist"});
    if (classes.has("car")) m.car = read_class(classes.child("car"));
    if (classes.has("pedestrian")) m.pedestrian = read_class(classes.child("pedestrian"));
    if (classes.has("cyclist")) m.cyclist = read_class(classes.child("cyclist"));
  }
  return m;
}

nlohmann::json sensor_model_to_json(const SensorModel& m) {
  nlohmann::json j{{"name", m.name},
                   {"description", m.description},
                   {"max_range", m.max_range},
                   {"half_field_of_view", m.half_field_of_view},
                   {"classes",
                    {{"car", class_json(m.car)},
                     {"pedestrian", class_json(m.pedestrian)},
                     {"cyclist", class_json(m.cyclist)}}}};
  if (m.score_units != ScoreUnits::Unknown) j["score_units"] = score_units_name(m.score_units);
  if (m.fitted_on)
    j["fitted_on"] = {{"dataset", m.fitted_on->dataset}, {"detections", m.fitted_on->detections}};
  return j;
}

SensorModel read_sensor_model_file(const std::string& path) {
  const std::string content = read_text_file(path);
  return sensor_model_from_json(parse_json_document(path, content), path);
}

SensorModel load_sensor_model(const std::string& preset_or_path) {
  const auto names = sensor_model_preset_names();
  if (std::find(names.begin(), names.end(), preset_or_path) != names.end())
    return sensor_model_preset(preset_or_path);
  return read_sensor_model_file(preset_or_path);
}

}  // namespace motbench::sim
