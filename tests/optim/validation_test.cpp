// Validation splits: k folds by sequence, and checks against tuning on the held-out sequences;
// a class's part of a space, checked against the configuration before a study starts.
#include <gtest/gtest.h>

#include "core/io/input_error.hpp"
#include "optim/tuning.hpp"
#include "optim/validation.hpp"
#include "robustness/robustness_support.hpp"

namespace motbench {
namespace {

using Names = std::vector<std::string>;

TEST(KFolds, EachSequenceIsHeldOutExactlyOnce) {
  const Names seqs = {"a", "b", "c", "d", "e"};
  const auto folds = k_folds(seqs, 2);
  ASSERT_EQ(folds.size(), 2u);
  EXPECT_EQ(folds[0].holdout, (Names{"a", "c", "e"}));
  EXPECT_EQ(folds[0].train, (Names{"b", "d"}));
  EXPECT_EQ(folds[1].holdout, (Names{"b", "d"}));
  EXPECT_EQ(folds[1].train, (Names{"a", "c", "e"}));
  const auto loo = k_folds(seqs, 5);  // leave one out
  for (std::size_t f = 0; f < 5; ++f) {
    EXPECT_EQ(loo[f].holdout, Names{seqs[f]});
    EXPECT_EQ(loo[f].train.size(), 4u);
  }
}

TEST(KFolds, RejectsImpossibleCounts) {
  EXPECT_THROW(k_folds({"a", "b"}, 1), InputError);
  EXPECT_THROW(k_folds({"a", "b"}, 3), InputError);
}

// The library names the setting, not a command-line flag (the CLI maps fields to its flags).
TEST(KFolds, ErrorsNameTheSettingNotAFlag) {
  try {
    (void)k_folds({"a", "b"}, 1);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "");
    EXPECT_EQ(e.field(), "folds");
    EXPECT_EQ(e.message(), "needs 2 to 2 folds (one per training sequence at most), got 1");
  }
  try {
    check_split({}, {"0001"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "");
    EXPECT_EQ(e.field(), "train");
  }
}

TEST(CheckSplit, RefusesOverlapAndEmptySplits) {
  EXPECT_NO_THROW(check_split({"0000", "0002"}, {"0001"}));
  try {
    check_split({"0000", "0001"}, {"0001"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("0001 is in both"), std::string::npos) << e.what();
  }
  EXPECT_THROW(check_split({}, {"0001"}), InputError);
  EXPECT_THROW(check_split({"0000"}, {}), InputError);
}

// One parameter, for cars only, over a configuration that has a gate for car and pedestrian.
ParameterSpace car_gate_space() {
  return ParameterSpace::parse(nlohmann::json::parse(R"({"preset": "demo", "parameters": [
      {"name": "gate", "path": "/classes/{class}/gate", "type": "real", "bounds": [0, 1],
       "classes": ["car"]}]})"),
                               "space.json");
}

const nlohmann::json kGates =
    nlohmann::json::parse(R"({"classes": {"car": {"gate": 0.5}, "pedestrian": {"gate": 0.5}}})");

TEST(ClassSpace, KeepsTheParametersOfTheClass) {
  const ParameterSpace s = class_space(car_gate_space(), "car", kGates, "preset demo");
  EXPECT_EQ(s.size(), 1u);
}

TEST(ClassSpace, RefusesAClassNoParameterAppliesTo) {
  test::expect_named_error(
      [] { (void)class_space(car_gate_space(), "pedestrian", kGates, "preset demo"); },
      "space.json", "/parameters", "classes", "class pedestrian");
}

TEST(ClassSpace, RefusesAPathTheConfigurationLacks) {
  const auto no_car_gate = nlohmann::json::parse(R"({"classes": {"car": {"noise": 1}}})");
  test::expect_named_error(
      [&] { (void)class_space(car_gate_space(), "car", no_car_gate, "preset demo"); },
      "preset demo", "/classes/car/gate", "gate", "unknown path");
}

}  // namespace
}  // namespace motbench
