// Dataset profiles: the built-in ones (sources, units, parameter sets, evaluations), a folder's
// dataset.json (read, written, refused when malformed) and the rules of a folder's profile with
// and without one.
#include "core/datasets/dataset_profile.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/datasets/dataset_catalogue.hpp"
#include "core/eval/protocol.hpp"
#include "core/io/input_error.hpp"
#include "core/io/text_file.hpp"
#include "core/sim/sensor_model.hpp"
#include "support/temp_folder.hpp"

namespace motbench {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> names_of(const DatasetProfile& p) {
  std::vector<std::string> out;
  for (const SourceProfile& s : p.sources) out.push_back(s.name);
  return out;
}

TEST(DatasetProfile, BuiltInSourcesCarryTheirUnitsAndParameterSets) {
  const DatasetProfile kitti = kitti_profile();
  EXPECT_EQ(names_of(kitti), (std::vector<std::string>{"labels", "pointrcnn"}));
  EXPECT_EQ(kitti.source("pointrcnn").units, ScoreUnits::Logits);
  EXPECT_EQ(kitti.source("pointrcnn").params, "kitti-pointrcnn");
  EXPECT_EQ(kitti.source("pointrcnn").sensor, SensorKind::Lidar);
  EXPECT_EQ(kitti.source("labels").params, "vod-smurf");
  ASSERT_EQ(kitti.evaluations.size(), 2u);
  EXPECT_EQ(kitti.evaluations[0].label(), "2d-iou");
  EXPECT_FALSE(kitti.evaluations[0].min_height);  // the protocol's 25 px
  EXPECT_EQ(kitti.evaluations[1].label(), "3d-iou");
  EXPECT_EQ(kitti.evaluations[1].min_height, -1.0);
  EXPECT_EQ(kitti.evaluations[1].extra_metrics, (std::vector<std::string>{"samota"}));

  const DatasetProfile vod = vod_profile();
  EXPECT_EQ(names_of(vod), (std::vector<std::string>{"labels", "smurf"}));
  EXPECT_EQ(vod.source("smurf").units, ScoreUnits::Probabilities);
  EXPECT_EQ(vod.source("smurf").params, "vod-smurf");
  EXPECT_EQ(vod.source("smurf").sensor, SensorKind::Radar);
  EXPECT_EQ(vod.protocol, "vod");
  EXPECT_EQ(vod.convention, FileConvention::VodRadar);
  ASSERT_EQ(vod.evaluations.size(), 1u);
  EXPECT_EQ(vod.evaluations[0].label(), "center-dist");

  const DatasetProfile synthetic = synthetic_profile();
  EXPECT_EQ(names_of(synthetic), (std::vector<std::string>{"labels", "lidar", "radar"}));
  EXPECT_EQ(synthetic.source("radar").params, "vod-smurf");
  EXPECT_EQ(synthetic.evaluations.size(), 2u);
}

TEST(DatasetProfile, ClassMappingIsTheDatasetsTypeTable) {
  bool rider_ignored = false;
  for (const TypeMapping& m : vod_profile().class_mapping)
    if (m.type == "rider") rider_ignored = m.category == Category::Other;
  EXPECT_TRUE(rider_ignored);
  bool van = false;
  for (const TypeMapping& m : kitti_profile().class_mapping)
    if (m.type == "van") van = m.category == Category::Van;
  EXPECT_TRUE(van);
}

// The readers apply exactly the profile's class mapping: every row, in its label files' own
// spelling and in upper case, reads as the row's category through the dataset's file
// convention (parse_type) and its protocol (Protocol::category_of_type).
TEST(DatasetProfile, TheReadersApplyTheClassMappingOfTheProfile) {
  const std::vector<DatasetProfile> profiles = {
      kitti_profile(), vod_profile(), synthetic_profile(),
      folder_profile("out/v", "vod", FileConvention::VodRadar, {"labels"}, std::nullopt)};
  for (const DatasetProfile& p : profiles) {
    const Protocol protocol = *find_protocol(p.protocol);
    ASSERT_FALSE(p.class_mapping.empty()) << p.protocol;
    for (const TypeMapping& m : p.class_mapping) {
      std::string upper(m.type);
      for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      for (const std::string& written : {std::string(m.type), upper}) {
        EXPECT_EQ(parse_type(written, p.convention), m.category) << written;
        if (protocol.convention == p.convention) {
          EXPECT_EQ(protocol.category_of_type(written), m.category) << written;
        }
      }
    }
  }
  EXPECT_EQ(parse_type("Bus", FileConvention::KittiCamera), std::nullopt);
}

TEST(DatasetProfile, AnyLabelsSourceIsProbabilitiesAndAnUnknownNameIsUnknown) {
  const DatasetProfile vod = vod_profile();
  const SourceProfile thinned = vod.source("labels:drop=cyclist:keep-every=2");
  EXPECT_EQ(thinned.units, ScoreUnits::Probabilities);
  EXPECT_EQ(thinned.params, "vod-smurf");
  const SourceProfile other = vod.source("results:/tmp/x");
  EXPECT_EQ(other.units, ScoreUnits::Unknown);
  EXPECT_EQ(other.params, "");
}

TEST(DatasetProfile, UnitsAndParameterSets) {
  EXPECT_EQ(parameter_set_for(ScoreUnits::Probabilities), "vod-smurf");
  EXPECT_EQ(parameter_set_for(ScoreUnits::Logits), "kitti-pointrcnn");
  EXPECT_EQ(parameter_set_for(ScoreUnits::Unknown), "");
  EXPECT_EQ(parse_score_units("logits"), ScoreUnits::Logits);
  EXPECT_EQ(parse_score_units("unknown"), std::nullopt);
  EXPECT_EQ(parse_sensor_kind("radar"), SensorKind::Radar);
  EXPECT_EQ(parse_sensor_kind("other"), std::nullopt);
}

TEST(FolderProfile, WithoutDatasetJsonKnownDetectorsKeepTheirUnitsOthersGetANote) {
  const DatasetProfile p = folder_profile("out/x", "vod", FileConvention::KittiCamera,
                                          {"pointrcnn", "radar", "mine", "labels"}, std::nullopt);
  EXPECT_EQ(names_of(p), (std::vector<std::string>{"pointrcnn", "radar", "mine", "labels"}));
  EXPECT_EQ(p.sources[0].params, "kitti-pointrcnn");
  EXPECT_EQ(p.sources[1].params, "vod-smurf");
  EXPECT_EQ(p.sources[2].units, ScoreUnits::Unknown);
  EXPECT_EQ(p.sources[2].params, "");
  EXPECT_EQ(p.sources[3].params, "vod-smurf");
  ASSERT_EQ(p.notes.size(), 1u);
  EXPECT_NE(p.notes[0].find("score units of mine are not declared (the folder has no "
                            "dataset.json)"),
            std::string::npos)
      << p.notes[0];
  ASSERT_EQ(p.evaluations.size(), 1u);
  EXPECT_EQ(p.evaluations[0].label(), "center-dist");
  EXPECT_EQ(folder_profile("k", "kitti", FileConvention::KittiCamera, {"labels"}, std::nullopt)
                .evaluations[0]
                .label(),
            "2d-iou");
}

TEST(FolderProfile, ADatasetJsonDecidesAndOnlyLabelsAreKnownBesides) {
  const std::vector<SourceProfile> declared{
      SourceProfile{"mine", SensorKind::Radar, ScoreUnits::Logits, "kitti-pointrcnn"}};
  const DatasetProfile p = folder_profile("out/x", "vod", FileConvention::KittiCamera,
                                          {"mine", "radar", "labels"}, declared);
  EXPECT_EQ(p.sources[0].units, ScoreUnits::Logits);
  EXPECT_EQ(p.sources[0].sensor, SensorKind::Radar);
  // Not declared: the file is the folder's word, so a name alone gives no units.
  EXPECT_EQ(p.sources[1].units, ScoreUnits::Unknown);
  EXPECT_EQ(p.sources[2].units, ScoreUnits::Probabilities);
  ASSERT_EQ(p.notes.size(), 1u);
  EXPECT_NE(p.notes[0].find("score units of radar are not declared, so presets run"),
            std::string::npos)
      << p.notes[0];
  EXPECT_THROW(folder_profile("out/x", "vod", FileConvention::KittiCamera, {"labels"}, declared),
               InputError);
}

class DatasetJsonTest : public ::testing::Test {
 protected:
  std::string write(const std::string& text) {
    const std::string path = (dir_ / "dataset.json").string();
    std::ofstream(path) << text;
    return path;
  }
  const test::TempFolder dir_{"dataset_json"};
};

TEST_F(DatasetJsonTest, RoundTrips) {
  const std::vector<SourceProfile> sources{
      SourceProfile{"a", SensorKind::Radar, ScoreUnits::Probabilities, "vod-smurf"},
      SourceProfile{"b", SensorKind::Other, ScoreUnits::Logits, "my-set"}};
  const std::string text = folder_profile_json(sources);
  EXPECT_EQ(text,
            "{\n  \"sources\": {\n    \"a\": {\n      \"score_units\": \"probabilities\",\n"
            "      \"sensor\": \"radar\"\n    },\n    \"b\": {\n      \"score_units\": "
            "\"logits\",\n      \"params\": \"my-set\"\n    }\n  }\n}\n");
  const std::vector<SourceProfile> back = read_folder_profile_file(write(text));
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].name, "a");
  EXPECT_EQ(back[0].sensor, SensorKind::Radar);
  EXPECT_EQ(back[0].params, "vod-smurf");
  EXPECT_EQ(back[1].units, ScoreUnits::Logits);
  EXPECT_EQ(back[1].params, "my-set");
}

TEST_F(DatasetJsonTest, BadFilesNameTheirPathAndField) {
  const auto error_of = [&](const std::string& text) {
    try {
      read_folder_profile_file(write(text));
    } catch (const InputError& e) {
      return e.where() + " " + e.field();
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of(R"({"sources": {"a": {"score_units": "percent"}}})"),
            "/sources/a/score_units score_units");
  EXPECT_EQ(error_of(R"({"sources": {"a": {}}})"), "/sources/a score_units");
  EXPECT_EQ(error_of(R"({"sources": {"a": {"score_units": "logits", "gain": 1}}})"),
            "/sources/a gain");
  EXPECT_EQ(error_of(R"({"sources": {"a": {"score_units": "logits", "sensor": "sonar"}}})"),
            "/sources/a/sensor sensor");
  EXPECT_EQ(error_of(R"({"sources": {"a": {"score_units": "logits", "simulates": "vod"}}})"),
            "/sources/a/simulates dataset");
  EXPECT_EQ(error_of(R"({"sources": {"a": {"score_units": "logits", "simulates":
                         {"dataset": "vod"}}}})"),
            "/sources/a/simulates detections");
  EXPECT_EQ(error_of(R"({"source": {}})"), " source");
  EXPECT_EQ(error_of(R"([])"), " ");
}

TEST(SimulatedSource, UnitsFromTheModelKindFromThePresetOrDoppler) {
  const SourceProfile radar = simulated_source("radar", sim::sensor_model_preset("radar"));
  EXPECT_EQ(radar.units, ScoreUnits::Probabilities);
  EXPECT_EQ(radar.params, "vod-smurf");
  EXPECT_EQ(radar.sensor, SensorKind::Radar);
  EXPECT_EQ(simulated_source("perfect", sim::sensor_model_preset("perfect")).sensor,
            SensorKind::Label);
  sim::SensorModel logits;
  logits.car.true_score = sim::ScoreDistribution{8, 3, -1, 16};
  EXPECT_EQ(simulated_source("fit", logits).units, ScoreUnits::Unknown);
  EXPECT_EQ(simulated_source("fit", logits).sensor, SensorKind::Other);
  logits.score_units = ScoreUnits::Logits;
  EXPECT_EQ(simulated_source("fit", logits).params, "kitti-pointrcnn");
  // A fitted model's real source becomes the simulated source's "simulates", and round-trips.
  EXPECT_FALSE(radar.simulates.has_value());
  logits.fitted_on = sim::FittedOn{"kitti", "pointrcnn"};
  const SourceProfile fit = simulated_source("fit", logits);
  EXPECT_EQ(fit.simulates, logits.fitted_on);
  const test::TempFolder dir("simulates");
  const std::string file = (dir.path() / "dataset.json").string();
  write_file_atomically(file, folder_profile_json(std::vector<SourceProfile>{fit}));
  EXPECT_EQ(read_folder_profile_file(file).at(0).simulates, logits.fitted_on);
  EXPECT_EQ(sim::sensor_model_from_json(sim::sensor_model_to_json(logits), "m.json").fitted_on,
            logits.fitted_on);
}

}  // namespace
}  // namespace motbench
