#include "skinpose/train/training_recipe.h"

#include <filesystem>

#include <fmt/format.h>

#include "skinpose/body/artist_body.h"
#include "skinpose/body/box_figure.h"
#include "skinpose/util/error.h"
#include "skinpose/util/notice.h"
#include "skinpose/util/random.h"

namespace skinpose {

void TrainingRecipe::check() const {
  if (subset_vertices.size() != 2) throw InvalidInputError("--subset-vertices: give MIN and MAX");
  if (subset_vertices[0] > subset_vertices[1]) throw InvalidInputError("--subset-vertices: MIN is above MAX");
  if (box_figures > 0.0 && (body.starts_with("boxes") || body.starts_with("fine-boxes"))) {
    throw InvalidInputError("--box-figures: --body is already made of boxes");
  }
  if (box_figures + low_poly + artist_characters > 0.9) {
    throw InvalidInputError("--box-figures, --low-poly and --artist-characters: together at most 0.9 of the batches");
  }
  if (artist_characters > 0.0 && artist_folder.empty()) throw InvalidInputError("--artist-characters: give --artist-folder");
}

nlohmann::json recipe_json(const TrainingRecipe& recipe, const std::string& body_description) {
  return {{"body", body_description},
          {"body_spec", recipe.body},
          {"vertices", recipe.vertices},
          {"noise", recipe.noise},
          {"subsets", recipe.subsets},
          {"subset_vertices", recipe.subset_vertices},
          {"library_poses", recipe.library_poses},
          {"recombine", recipe.recombine},
          {"anatomical", recipe.anatomical},
          {"native_skinning", recipe.native_skinning},
          {"bone_perturbation_degrees", recipe.bone_perturbation_degrees},
          {"self_pairs", recipe.self_pairs},
          {"yaw_degrees", recipe.yaw_degrees},
          {"tilt_degrees", recipe.tilt_degrees},
          {"turn_around", recipe.turn_around},
          {"stylised", recipe.stylised.probability},
          {"stylised_scale", recipe.stylised.max_scale},
          {"stylised_thickness", recipe.stylised.max_thickness},
          {"box_figures", recipe.box_figures},
          {"low_poly", recipe.low_poly},
          {"mocap_poses", recipe.mocap.probability},
          {"artist_characters", recipe.artist_characters}};
}

TrainingRecipe recipe_from_json(const nlohmann::json& json, const std::string& source) {
  if (!json.is_object()) throw InvalidInputError(fmt::format("{}: records no training recipe", source));
  TrainingRecipe recipe;
  const auto read = [&](const char* key, auto& field) {
    if (!json.contains(key)) return;
    try {
      field = json.at(key).get<std::remove_reference_t<decltype(field)>>();
    } catch (const nlohmann::json::exception&) {
      throw InvalidInputError(fmt::format("{}: the recipe's '{}' is a {} of the wrong kind", source, key, json.at(key).type_name()));
    }
  };
  read("body_spec", recipe.body);
  read("vertices", recipe.vertices);
  read("noise", recipe.noise);
  read("subsets", recipe.subsets);
  read("subset_vertices", recipe.subset_vertices);
  read("library_poses", recipe.library_poses);
  read("recombine", recipe.recombine);
  read("anatomical", recipe.anatomical);
  read("native_skinning", recipe.native_skinning);
  read("bone_perturbation_degrees", recipe.bone_perturbation_degrees);
  read("self_pairs", recipe.self_pairs);
  read("yaw_degrees", recipe.yaw_degrees);
  read("tilt_degrees", recipe.tilt_degrees);
  read("turn_around", recipe.turn_around);
  read("stylised", recipe.stylised.probability);
  read("stylised_scale", recipe.stylised.max_scale);
  read("stylised_thickness", recipe.stylised.max_thickness);
  read("box_figures", recipe.box_figures);
  read("low_poly", recipe.low_poly);
  read("mocap_poses", recipe.mocap.probability);
  read("artist_characters", recipe.artist_characters);
  return recipe;
}

const std::vector<std::string>& held_out_artist_meshes() {
  static const std::vector<std::string> meshes = {"m_tunic_short", "f_dress", "m_armor_tunic_long"};
  return meshes;
}

RecipeData make_training_data(const TrainingRecipe& recipe, std::uint64_t seed, std::uint64_t validation_seed) {
  recipe.check();
  PairGeneratorOptions generator_options;
  generator_options.input_noise = recipe.noise;
  generator_options.library_probability = recipe.library_poses;
  generator_options.limb_recombination = recipe.recombine;
  generator_options.anatomical_probability = recipe.anatomical;
  generator_options.native_probability = recipe.native_skinning;
  generator_options.bone_perturbation_degrees = recipe.bone_perturbation_degrees;
  generator_options.identical_pair_probability = recipe.self_pairs;
  generator_options.same_body_probability = recipe.self_pairs;
  generator_options.poses.max_yaw_degrees = recipe.yaw_degrees;
  generator_options.max_tilt_degrees = recipe.tilt_degrees;
  generator_options.turn_around_probability = recipe.turn_around;
  RecipeData out;
  out.body = std::shared_ptr<const BodyModel>(open_body_model(recipe.body, recipe.vertices));
  set_stylised(*out.body, recipe.stylised, generator_options);
  set_mocap_poses(*out.body, recipe.mocap, generator_options);
  TrainingData& data = out.data;
  data.validation = std::make_shared<const PairGenerator>(out.body, generator_options);
  if (recipe.subsets == 1) data.generators.push_back(data.validation);
  for (int s = 0; recipe.subsets > 1 && s < recipe.subsets; ++s) {
    // Vertex counts spread evenly over the range; each subset another simplification.
    const int low = recipe.subset_vertices[0], high = recipe.subset_vertices[1];
    const int vertices = low + (high - low) * s / (recipe.subsets - 1);
    data.generators.push_back(std::make_shared<const PairGenerator>(
        std::shared_ptr<const BodyModel>(open_body_model(recipe.body, vertices, mix_seed(seed + static_cast<std::uint64_t>(s)) | 1u)), generator_options));
  }
  // Box figures (body/box_figure.h): a coarse and a fine one at each end of the subsets'
  // vertex range, drawn for a share of the batches.
  if (recipe.box_figures > 0.0) {
    int index = 0;
    for (const BoxLayout layout : {BoxLayout::coarse, BoxLayout::fine}) {
      for (const int vertices : recipe.subset_vertices) {
        const std::string spec = fmt::format("{}:{}", box_layout_name(layout), recipe.body);
        const std::uint64_t subset_seed = mix_seed(seed + 0x626f78ull + static_cast<std::uint64_t>(index++)) | 1u;
        data.box_generators.push_back(
            std::make_shared<const PairGenerator>(std::shared_ptr<const BodyModel>(open_body_model(spec, vertices, subset_seed)), generator_options));
      }
    }
    data.box_share = recipe.box_figures;
  }
  // Low-poly bodies: the body simplified to a few hundred vertices, each pair then
  // subdivided once, as prepare_mesh subdivides a low-poly file (infer/facing.h).
  if (recipe.low_poly > 0.0) {
    PairGeneratorOptions low_poly_options = generator_options;
    low_poly_options.midpoint_subdivisions = 1;
    int index = 0;
    for (const int vertices : {150, 300, 450}) {
      const std::uint64_t subset_seed = mix_seed(seed + 0x6c6f77ull + static_cast<std::uint64_t>(index++)) | 1u;
      data.low_poly_generators.push_back(
          std::make_shared<const PairGenerator>(std::shared_ptr<const BodyModel>(open_body_model(recipe.body, vertices, subset_seed)), low_poly_options));
    }
    data.low_poly_share = recipe.low_poly;
  }
  // Artist-skinned characters: one generator a mesh, at its own resolution (below the
  // subsets' largest), never the benchmarks' people.
  if (recipe.artist_characters > 0.0) {
    for (const std::filesystem::path& file : artist_meshes(recipe.artist_folder, held_out_artist_meshes())) {
      try {
        const auto body = std::make_shared<const ArtistBody>(file, out.body, recipe.subset_vertices[1]);
        data.artist_generators.push_back(std::make_shared<const PairGenerator>(body, generator_options));
      } catch (const InvalidInputError& error) {
        notice(fmt::format("--artist-folder: skipped: {}", error.what()));
      }
    }
    if (data.artist_generators.empty()) throw InvalidInputError(fmt::format("{}: no artist mesh with a person's skeleton", recipe.artist_folder));
    data.artist_share = recipe.artist_characters;
  }
  if (out.body->has_native_skinning()) {
    // Tuning pairs of the native protocol at a subset of their own (never a test seed's).
    data.native_validation = std::make_shared<const PairGenerator>(
        std::shared_ptr<const BodyModel>(open_body_model(recipe.body, recipe.vertices, mix_seed((validation_seed != 0 ? validation_seed : seed) ^ 0x74756e65ull) | 1u)),
        native_protocol_options());
  }
  return out;
}

}  // namespace skinpose
