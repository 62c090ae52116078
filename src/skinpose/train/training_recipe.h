#pragma once
/// \file training_recipe.h
/// What a run trains on (docs/training_data.md, "Training on the task"): the body and its
/// resolution, the vertex subsets, the pose and frame distributions, and the kinds of bodies
/// mixed in. A model file records it (`data` in its metadata: recipe_json), and `skinpose
/// train --recipe MODEL` reads it back (recipe_from_json), so a recorded run can be made again;
/// make_training_data builds the generators. The defaults are the seed's generator.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "skinpose/body/body_model.h"
#include "skinpose/data/generator_settings.h"
#include "skinpose/train/trainer.h"

namespace skinpose {

struct TrainingRecipe {
  std::string body = "makehuman";  ///< open_body_model's spec
  int vertices = kDefaultNetworkVertexCount;  ///< the network's resolution
  float noise = 0.002f;            ///< Gaussian noise on input vertices (meters)
  int subsets = 1;                 ///< random vertex subsets per body (1: the network's own only)
  std::vector<int> subset_vertices = {700, 1500};  ///< MIN MAX vertex counts of the subsets
  double library_poses = 0.15;     ///< a pose from the training BVH library
  double recombine = 0.0;          ///< a library pose takes limbs from other poses
  double anatomical = 0.0;         ///< an extreme anatomical pose (sitting, kneeling, …)
  double native_skinning = 0.0;    ///< a pair posed by MakeHuman's own 163-bone skinning
  float bone_perturbation_degrees = 8.0f;  ///< natively posed pairs: random turn of every bone
  double self_pairs = 0.0;         ///< reference = source, and again the source's body in another pose
  float yaw_degrees = 0.0f;        ///< random turn about the vertical, up to ±
  float tilt_degrees = 0.0f;       ///< random tilt about a horizontal axis, up to ±
  double turn_around = 0.0;        ///< a body turned round 180° (faces away)
  StylisedSettings stylised;
  MocapSettings mocap;             ///< its folder is this machine's, never recorded
  double box_figures = 0.0;        ///< share of the batches of bodies rebuilt from boxes
  double low_poly = 0.0;           ///< share of the batches of low-poly bodies
  /// Share of the batches of artist-skinned characters (body/artist_body.h), one generator a
  /// mesh found under `artist_folder` (this machine's, never recorded), less the
  /// benchmarks' people (held_out_artist_meshes).
  double artist_characters = 0.0;
  std::string artist_folder;

  /// Throws InvalidInputError for settings that cannot go together (MIN above MAX, boxes of
  /// boxes, more than 0.9 of the batches from other bodies).
  void check() const;
};

/// The meshes of the people the real-character and cross-character benchmarks pose (0 A.D.'s
/// man, woman and soldier: scripts/zero_ad_art.sh's zero_ad_people), by file stem: training
/// never sees them.
const std::vector<std::string>& held_out_artist_meshes();

/// The recipe as a model file records it; `body_description` is the body's own words.
nlohmann::json recipe_json(const TrainingRecipe& recipe, const std::string& body_description);

/// The recipe a model file recorded. Keys it lacks (older models recorded fewer: the body's
/// spec and the resolution since 22 Dec) keep the defaults. Throws InvalidInputError naming
/// `source` where the record is not an object or a value has the wrong type.
TrainingRecipe recipe_from_json(const nlohmann::json& json, const std::string& source);

struct RecipeData {
  std::shared_ptr<const BodyModel> body;  ///< at the network's resolution
  TrainingData data;
};

/// The generators of a run of `seed` (the subsets' simplifications and the training pairs'
/// stream), its native tuning pairs from `validation_seed` (0: from `seed`).
RecipeData make_training_data(const TrainingRecipe& recipe, std::uint64_t seed, std::uint64_t validation_seed);

}  // namespace skinpose
