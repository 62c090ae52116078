#include "skinpose/body/makehuman_shape.h"

#include <map>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "skinpose/util/error.h"

namespace skinpose {
namespace {

const std::vector<std::string> kNames = {
    "macrodetails/african-female-young",
    "macrodetails/caucasian-male-old",
    "macrodetails/universal-male-young-maxmuscle-averageweight",
    "macrodetails/height/male-young-averagemuscle-averageweight-maxheight",
    "breast/female-young-averagemuscle-averageweight-maxcup-averagefirmness",
    "breast/breast-dist-decr",
    "breast/breast-dist-incr",
    "measure/measure-waist-circ-decr",
    "measure/measure-waist-circ-incr",
    "stomach/stomach-navel-down",
    "stomach/stomach-navel-up",
    "stomach/stomach-navel-in",
    "stomach/stomach-navel-out",
    "bodyshapes/bodyshapes-elvs-fem-apple",
};

std::map<std::string, float> weights_by_target(const MakeHumanShapeSpace& space, const std::vector<float>& shape) {
  std::map<std::string, float> weights;
  for (const auto& [rule, weight] : space.target_weights(shape)) weights[space.rules()[rule].target] = weight;
  return weights;
}

TEST(MakeHumanShape, ParametersComeFromTheTargetNames) {
  const MakeHumanShapeSpace space(kNames);
  EXPECT_EQ(space.parameter_count(), 11 + 4 + 1);  // macros, 4 slider pairs, 1 bodyshape
  EXPECT_NO_THROW(space.parameter_index("measure/measure-waist-circ-decr|incr"));
  EXPECT_NO_THROW(space.parameter_index("stomach/stomach-navel-down|up"));
  EXPECT_NO_THROW(space.parameter_index("stomach/stomach-navel-in|out"));
  EXPECT_NO_THROW(space.parameter_index("bodyshapes/bodyshapes-elvs-fem-apple"));
  EXPECT_THROW(space.parameter_index("nose"), InvalidInputError);
}

TEST(MakeHumanShape, MacroWeightIsTheProductOfCategoryWeights) {
  const MakeHumanShapeSpace space(kNames);
  std::vector<float> shape = space.default_shape();
  shape[0] = 0.8f;   // gender: male 0.8, female 0.2
  shape[1] = 0.75f;  // age: young 0.5, old 0.5
  shape[2] = 0.9f;   // muscle: max 0.8, average 0.2
  shape[3] = 0.5f;   // weight: average 1
  shape[4] = 0.6f;   // height: max 0.2
  shape[6] = 0.7f;   // cup: max 0.4, average 0.6
  shape[7] = 0.5f;   // firmness: average 1
  shape[8] = 0.5f, shape[9] = 0.0f, shape[10] = 0.5f;  // african 0.5, caucasian 0.5
  const auto weights = weights_by_target(space, shape);
  EXPECT_FLOAT_EQ(weights.at("macrodetails/african-female-young"), 0.5f * 0.2f * 0.5f);
  EXPECT_FLOAT_EQ(weights.at("macrodetails/caucasian-male-old"), 0.5f * 0.8f * 0.5f);
  EXPECT_FLOAT_EQ(weights.at("macrodetails/universal-male-young-maxmuscle-averageweight"), 0.8f * 0.5f * 0.8f * 1.0f);
  EXPECT_NEAR(weights.at("macrodetails/height/male-young-averagemuscle-averageweight-maxheight"), 0.8f * 0.5f * 0.2f * 1.0f * 0.2f, 1e-6f);
  EXPECT_NEAR(weights.at("breast/female-young-averagemuscle-averageweight-maxcup-averagefirmness"), 0.2f * 0.5f * 0.2f * 1.0f * 0.4f * 1.0f, 1e-6f);
}

TEST(MakeHumanShape, AgeHatFunctionsHaveTheReadmeKnots) {
  const MakeHumanShapeSpace space({"macrodetails/african-female-baby", "macrodetails/african-female-child", "macrodetails/african-female-young",
                                   "macrodetails/african-female-old"});
  std::vector<float> shape = space.default_shape();
  shape[0] = 0.0f;
  shape[8] = 1.0f, shape[9] = 0.0f, shape[10] = 0.0f;
  shape[1] = 0.1875f;
  EXPECT_FLOAT_EQ(weights_by_target(space, shape).at("macrodetails/african-female-child"), 1.0f);
  shape[1] = 0.34375f;  // half way child → young
  auto weights = weights_by_target(space, shape);
  EXPECT_FLOAT_EQ(weights.at("macrodetails/african-female-child"), 0.5f);
  EXPECT_FLOAT_EQ(weights.at("macrodetails/african-female-young"), 0.5f);
  shape[1] = 0.1f;
  weights = weights_by_target(space, shape);
  EXPECT_NEAR(weights.at("macrodetails/african-female-baby"), 1.0f - 0.1f / 0.1875f, 1e-6f);
}

TEST(MakeHumanShape, SlidersPickOneSide) {
  const MakeHumanShapeSpace space(kNames);
  std::vector<float> shape = space.default_shape();
  shape[space.parameter_index("measure/measure-waist-circ-decr|incr")] = -0.4f;
  shape[space.parameter_index("stomach/stomach-navel-in|out")] = 0.3f;
  const auto weights = weights_by_target(space, shape);
  EXPECT_FLOAT_EQ(weights.at("measure/measure-waist-circ-decr"), 0.4f);
  EXPECT_FALSE(weights.contains("measure/measure-waist-circ-incr"));
  EXPECT_FLOAT_EQ(weights.at("stomach/stomach-navel-out"), 0.3f);
  EXPECT_FALSE(weights.contains("stomach/stomach-navel-up"));
}

TEST(MakeHumanShape, JsonRoundTripAndValidation) {
  const MakeHumanShapeSpace space(kNames);
  Random random(4);
  for (int i = 0; i < 20; ++i) {
    const std::vector<float> shape = space.sample(random);
    EXPECT_GE(shape[1], 0.45f);  // adults
    EXPECT_EQ(space.from_json(space.to_json(shape)), shape);
  }
  EXPECT_THROW(space.from_json(nlohmann::json{{"height", 1.5}}), InvalidInputError);
  EXPECT_THROW(space.from_json(nlohmann::json{{"wingspan", 0.5}}), InvalidInputError);
  EXPECT_NO_THROW(space.from_json(nlohmann::json{{"measure/measure-waist-circ-decr|incr", -0.5}}));
}

}  // namespace
}  // namespace skinpose
