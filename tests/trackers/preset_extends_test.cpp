// A preset that "extends" another: the other's configuration (with the parameter set's values for
// it) and then its own on top; its parameter sets fall back to the other's (its tuning space too:
// tests/optim/default_space_test.cpp). And the one catalogue preset built so, ab3dmot-mh-doppler.

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "core/io/input_error.hpp"
#include "support/temp_folder.hpp"
#include "trackers/config/preset_catalog.hpp"
#include "trackers/config/tracker_config.hpp"

namespace motbench {
namespace {

using nlohmann::json;

std::string write(const test::TempFolder& dir, const std::string& name, const json& j) {
  const std::string path = (dir.path() / name).string();
  std::ofstream(path) << j.dump();
  return path;
}

// Every class's resolved pipeline.
json classes_of(const TrackerConfig& c) {
  return c.resolved().at("classes");
}

TEST(PresetExtends, AFileThatExtendsAPresetIsThatPresetWithItsOwnValuesOnTop) {
  const test::TempFolder dir("extends");
  const std::string file = write(dir, "mine.json",
                                 {{"name", "mine"},
                                  {"extends", "ab3dmot-mh"},
                                  {"pipeline", {{"similarity", {{"threshold", 7}}}}},
                                  {"classes", {{"pedestrian", {{"life", {{"max_age", 5}}}}}}}});
  json expected = classes_of(load_tracker_config("ab3dmot-mh", "kitti-pointrcnn"));
  for (auto& [cls, pipeline] : expected.items()) pipeline["similarity"]["threshold"] = 7;
  expected["pedestrian"]["life"]["max_age"] = 5;
  const TrackerConfig mine = load_tracker_config(file, "kitti-pointrcnn");
  EXPECT_EQ(classes_of(mine), expected);
  EXPECT_EQ(mine.name(), "mine");
}

TEST(PresetExtends, ChainsOfExtensionsApplyInOrderAndABadBaseIsAnError) {
  const test::TempFolder dir("extends");
  // The catalogue preset ab3dmot-mh-doppler extends ab3dmot-mh; a file may extend it in turn.
  const std::string file =
      write(dir, "deeper.json",
            {{"extends", "ab3dmot-mh-doppler"},
             {"pipeline", {{"prediction", {{"doppler", {{"variance", 1}}}}}}}});
  json expected = classes_of(load_tracker_config("ab3dmot-mh", "vod-smurf"));
  for (auto& [cls, pipeline] : expected.items())
    pipeline["prediction"]["doppler"] = {{"velocity", "relative"}, {"variance", 1}};
  EXPECT_EQ(classes_of(load_tracker_config(file, "vod-smurf")), expected);

  const std::string self = write(dir, "loop.json", {{"extends", "loop"}});
  EXPECT_THROW(load_tracker_config(self), InputError);  // "loop" is no catalogue preset
  const std::string bad = write(dir, "bad.json", {{"extends", 3}});
  try {
    load_tracker_config(bad);
    FAIL() << "a number as \"extends\" was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("extends"), std::string::npos) << e.what();
  }
}

TEST(PresetExtends, ParameterSetsFallBackToTheExtendedPreset) {
  EXPECT_EQ(extended_preset("ab3dmot-mh-doppler"), std::optional<std::string>("ab3dmot-mh"));
  EXPECT_EQ(extended_preset("ab3dmot-mh"), std::nullopt);
  for (const std::string set : {"kitti-pointrcnn", "vod-smurf"}) {
    EXPECT_FALSE(params_json(set, "ab3dmot-mh-doppler").has_value()) << set;
    EXPECT_TRUE(has_params(set, "ab3dmot-mh-doppler")) << set;
  }
  EXPECT_FALSE(has_params("vod-smurf", "no-such-preset"));
}

TEST(PresetExtends, TheDopplerPresetIsAb3dmotMhWithTheRelativeDoppler) {
  for (const std::string set : {"", "kitti-pointrcnn", "vod-smurf"}) {
    json expected = classes_of(load_tracker_config("ab3dmot-mh", set));
    for (auto& [cls, pipeline] : expected.items())
      pipeline["prediction"]["doppler"] = {{"velocity", "relative"}};
    const TrackerConfig doppler = load_tracker_config("ab3dmot-mh-doppler", set);
    EXPECT_EQ(classes_of(doppler), expected) << set;
    EXPECT_EQ(doppler.name(), "ab3dmot-mh-doppler");
  }
}

}  // namespace
}  // namespace motbench
