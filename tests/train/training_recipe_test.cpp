#include "skinpose/train/training_recipe.h"

#include <gtest/gtest.h>

#include "skinpose/util/error.h"
#include "support/expect_error.h"

namespace skinpose {
namespace {

TEST(TrainingRecipe, ARecordReadsBackAsTheRecipeThatWroteIt) {
  TrainingRecipe recipe;
  recipe.body = "quadruped";
  recipe.vertices = 1200;
  recipe.subsets = 8;
  recipe.subset_vertices = {600, 1400};
  recipe.turn_around = 0.25;
  recipe.stylised = {0.3, 2.0f, 1.5f};
  recipe.mocap.probability = 0.3;
  recipe.mocap.folder = "/somewhere/mocap";  // this machine's: not recorded
  recipe.box_figures = 0.1;
  recipe.artist_characters = 0.2;
  recipe.artist_folder = "/somewhere/actors";  // this machine's too
  const nlohmann::json json = recipe_json(recipe, "the procedural quadruped");
  EXPECT_EQ(json["body"], "the procedural quadruped");
  const TrainingRecipe back = recipe_from_json(json, "m.pt");
  EXPECT_EQ(recipe_json(back, "the procedural quadruped"), json);
  EXPECT_TRUE(back.mocap.folder.empty());
  EXPECT_TRUE(back.artist_folder.empty());
  EXPECT_DOUBLE_EQ(back.artist_characters, 0.2);
}

TEST(TrainingRecipe, AnOlderRecordKeepsTheDefaultsOfWhatItLacks) {
  // What models before 22 Dec recorded: no body spec, no resolution.
  const TrainingRecipe recipe = recipe_from_json({{"body", "MakeHuman (13380 vertices)"}, {"subsets", 8}, {"yaw_degrees", 90.0}}, "old.pt");
  EXPECT_EQ(recipe.body, "makehuman");
  EXPECT_EQ(recipe.vertices, kDefaultNetworkVertexCount);
  EXPECT_EQ(recipe.subsets, 8);
  EXPECT_FLOAT_EQ(recipe.yaw_degrees, 90.0f);
}

TEST(TrainingRecipe, ABrokenRecordIsAOneLineErrorNamingTheFile) {
  EXPECT_EQ(test::error_message<InvalidInputError>([] { recipe_from_json(nullptr, "m.pt"); }), "m.pt: records no training recipe");
  const std::string message = test::error_message<InvalidInputError>([] { recipe_from_json({{"subsets", "eight"}}, "m.pt"); });
  EXPECT_EQ(message, "m.pt: the recipe's 'subsets' is a string of the wrong kind");
  TrainingRecipe mixed;
  mixed.box_figures = 0.5;
  mixed.low_poly = 0.5;
  EXPECT_NE(test::error_message<InvalidInputError>([&] { mixed.check(); }).find("at most 0.9"), std::string::npos);
  TrainingRecipe artists;
  artists.artist_characters = 0.3;
  EXPECT_EQ(test::error_message<InvalidInputError>([&] { artists.check(); }), "--artist-characters: give --artist-folder");
}

}  // namespace
}  // namespace skinpose
