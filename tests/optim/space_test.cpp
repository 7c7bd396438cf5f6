// ParameterSpace: parsing, unit-cube mapping, applying to a configuration, and errors that name
// the JSON path for unknown paths, empty bounds and type mismatches.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/io/input_error.hpp"
#include "optim/space.hpp"
#include "support/temp_folder.hpp"

namespace motbench {
namespace {

using nlohmann::json;

json config() {
  return json::parse(R"({"classes": {
      "car": {"life": {"min_hits": 3, "max_age": 2}, "gate": 0.01, "noise": 1.0},
      "pedestrian": {"life": {"min_hits": 1, "max_age": 4}, "gate": -0.4, "noise": 2.0}},
    "name": "x"})");
}

json space_json() {
  return json::parse(R"({"preset": "demo", "parameters": [
      {"name": "min_hits", "path": "/classes/{class}/life/min_hits", "type": "integer",
       "bounds": [1, 4]},
      {"name": "gate", "path": "/classes/{class}/gate", "type": "real", "bounds": [-0.5, 0.5]},
      {"name": "noise", "path": "/classes/{class}/noise", "type": "log-real",
       "bounds": [0.01, 100], "classes": ["Car"]}]})");
}

// The message of the InputError that `f` throws ("" when none).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ParameterSpace, ForClassSelectsAndResolvesPaths) {
  const auto space = ParameterSpace::parse(space_json(), "space.json");
  EXPECT_EQ(space.preset(), "demo");
  const auto car = space.for_class("car");
  ASSERT_EQ(car.size(), 3u);
  EXPECT_EQ(car.parameters()[0].path, "/classes/car/life/min_hits");
  EXPECT_EQ(car.parameters()[2].classes, std::vector<std::string>{"car"});  // "Car" normalised
  const auto ped = space.for_class("pedestrian");
  ASSERT_EQ(ped.size(), 2u);  // noise applies to car only
  EXPECT_EQ(ped.parameters()[1].path, "/classes/pedestrian/gate");
}

TEST(ParameterSpace, IntegerBinsHaveEqualWidth) {
  const auto p = ParameterSpace::parse(space_json(), "s").parameters()[0];  // [1, 4]: 4 bins
  EXPECT_EQ(p.from_unit(0.0), 1);
  EXPECT_EQ(p.from_unit(0.2499), 1);
  EXPECT_EQ(p.from_unit(0.25), 2);
  EXPECT_EQ(p.from_unit(0.7499), 3);
  EXPECT_EQ(p.from_unit(1.0), 4);
  EXPECT_DOUBLE_EQ(p.to_unit(3), 0.625);  // centre of bin [0.5, 0.75)
  EXPECT_EQ(p.from_unit(p.to_unit(3)), 3);
  EXPECT_DOUBLE_EQ(p.to_unit(9), 0.875);  // clamped to 4
}

TEST(ParameterSpace, LogRealMapsGeometrically) {
  const auto p = ParameterSpace::parse(space_json(), "s").parameters()[2];  // [0.01, 100]
  EXPECT_NEAR(p.from_unit(0.5), 1.0, 1e-12);
  EXPECT_NEAR(p.from_unit(0.25), 0.1, 1e-12);
  EXPECT_EQ(p.from_unit(0.0), 0.01);
  EXPECT_EQ(p.from_unit(1.0), 100);
  EXPECT_NEAR(p.to_unit(10), 0.75, 1e-12);
}

TEST(ParameterSpace, ReadAndApplyRoundTrip) {
  const auto car = ParameterSpace::parse(space_json(), "s").for_class("car");
  EXPECT_EQ(car.read(config()), (std::vector<double>{3, 0.01, 1.0}));
  const std::vector<double> values{2, 0.25, 0.5};
  const json tuned = car.apply(config(), values);
  EXPECT_TRUE(tuned["classes"]["car"]["life"]["min_hits"].is_number_integer());
  EXPECT_EQ(tuned["classes"]["car"]["life"]["min_hits"].get<int>(), 2);
  EXPECT_EQ(tuned["classes"]["car"]["gate"].get<double>(), 0.25);
  EXPECT_EQ(tuned["classes"]["car"]["noise"].get<double>(), 0.5);
  // Everything else is untouched.
  json expected = config();
  expected["classes"]["car"]["life"]["min_hits"] = 2;
  expected["classes"]["car"]["gate"] = 0.25;
  expected["classes"]["car"]["noise"] = 0.5;
  EXPECT_EQ(tuned, expected);
  EXPECT_EQ(car.read(tuned), values);
}

TEST(ParameterSpace, UnknownPathNamesThePath) {
  auto s = space_json();
  s["parameters"][1]["path"] = "/classes/{class}/gat";
  const auto car = ParameterSpace::parse(s, "space.json").for_class("car");
  const std::string msg = error_of([&] { car.validate(config(), "preset demo"); });
  EXPECT_NE(msg.find("preset demo at /classes/car/gat"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown path"), std::string::npos) << msg;
  EXPECT_NE(msg.find("space.json"), std::string::npos) << msg;
}

TEST(ParameterSpace, EmptyBoundsNameTheParameter) {
  auto s = space_json();
  s["parameters"][1]["bounds"] = {0.3, 0.3};
  const std::string msg = error_of([&] { ParameterSpace::parse(s, "space.json"); });
  EXPECT_NE(msg.find("space.json at /parameters/1/bounds"), std::string::npos) << msg;
  EXPECT_NE(msg.find("empty bounds [0.3, 0.3]"), std::string::npos) << msg;
  EXPECT_NE(msg.find("/classes/{class}/gate"), std::string::npos) << msg;
  s["parameters"][1]["bounds"] = {0.5, -0.5};
  EXPECT_NE(error_of([&] { ParameterSpace::parse(s, "s"); }).find("empty bounds"),
            std::string::npos);
}

TEST(ParameterSpace, TypeMismatchNamesThePath) {
  auto c = config();
  c["classes"]["car"]["life"]["min_hits"] = 2.5;  // an integer parameter on a real value
  const auto car = ParameterSpace::parse(space_json(), "space.json").for_class("car");
  std::string msg = error_of([&] { car.validate(c, "preset demo"); });
  EXPECT_NE(msg.find("at /classes/car/life/min_hits"), std::string::npos) << msg;
  EXPECT_NE(msg.find("type mismatch"), std::string::npos) << msg;
  EXPECT_NE(msg.find("integer"), std::string::npos) << msg;
  c = config();
  c["classes"]["car"]["gate"] = "wide";  // a real parameter on a string
  msg = error_of([&] { car.validate(c, "preset demo"); });
  EXPECT_NE(msg.find("at /classes/car/gate"), std::string::npos) << msg;
  EXPECT_NE(msg.find("\"wide\""), std::string::npos) << msg;
  c = config();
  c["classes"]["car"]["life"] = 3;  // the path runs through a number
  msg = error_of([&] { car.validate(c, "preset demo"); });
  EXPECT_NE(msg.find("unknown path"), std::string::npos) << msg;
}

TEST(ParameterSpace, MalformedEntriesAreRejectedWithTheirPath) {
  struct Case {
    const char* key;
    json value;
    const char* where;
    const char* words;
  };
  const Case cases[] = {
      {"tpye", "real", "/parameters/0/tpye", "unknown key"},
      {"type", "float", "/parameters/0/type", "expected \"real\""},
      {"bounds", json::array({1}), "/parameters/0/bounds", "two numbers"},
      {"bounds", json::array({1.5, 4}), "/parameters/0/bounds", "integer bounds"},
      {"classes", json::array({"truck"}), "/parameters/0/classes/0", "unknown class"},
      {"path", "classes/car", "/parameters/0/path", "not a JSON pointer"},
  };
  for (const auto& c : cases) {
    auto s = space_json();
    s["parameters"][0][c.key] = c.value;
    const std::string msg = error_of([&] { ParameterSpace::parse(s, "s.json"); });
    EXPECT_NE(msg.find(std::string("s.json at ") + c.where), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.words), std::string::npos) << msg;
  }
  auto s = space_json();
  s["parameters"][2]["bounds"] = {0, 1};  // log-real needs positive bounds
  EXPECT_NE(error_of([&] { ParameterSpace::parse(s, "s"); }).find("positive bounds"),
            std::string::npos);
  s = space_json();
  s["parameters"][1]["name"] = "min_hits";  // the same name twice for one class
  EXPECT_NE(error_of([&] { ParameterSpace::parse(s, "s"); }).find("already used"),
            std::string::npos);
  EXPECT_NE(error_of([] { ParameterSpace::parse(json::object(), "s"); }).find("/parameters"),
            std::string::npos);
}

TEST(ParameterSpace, LoadReportsBadJsonWithTheFileName) {
  const test::TempFolder dir("bad_space");
  const std::string path = dir.write("space.json", "{\"parameters\": [");
  const std::string msg = error_of([&] { ParameterSpace::load(path); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("not valid JSON"), std::string::npos) << msg;
}

}  // namespace
}  // namespace motbench
