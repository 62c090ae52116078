#include "skinpose/data/pair_dataset.h"

#include <atomic>
#include <mutex>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "skinpose/io/obj_io.h"
#include "skinpose/util/atomic_file.h"
#include "skinpose/util/error.h"
#include "skinpose/util/json_file.h"
#include "skinpose/util/parallel_for.h"
#include "skinpose/util/progress_bar.h"
#include "skinpose/util/read_file.h"

namespace skinpose {

namespace {

constexpr const char* kManifestFormat = "skinpose-pairs";
constexpr int kManifestVersion = 1;

std::string stem(long long index) { return fmt::format("{:05}", index); }

nlohmann::json parameters_json(const BodyModel& body, const BodyParameters& parameters) {
  nlohmann::json json = {{"shape", body.shape_to_json(parameters.shape)}, {"pose", pose_to_json(parameters.pose)}, {"pose_source", parameters.pose_source}};
  if (!parameters.proportions.empty()) json["proportions"] = parameters.proportions;
  if (!parameters.thickness.empty()) json["thickness"] = parameters.thickness;
  return json;
}

}  // namespace

void write_pair_dataset(const std::filesystem::path& directory, const PairGenerator& generator, const PairDatasetOptions& options) {
  if (options.pairs < 1) throw InvalidInputError(fmt::format("--pairs: expected at least 1, got {}", options.pairs));
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error || !std::filesystem::is_directory(directory)) {
    throw IoError(fmt::format("{}: cannot create the folder ({})", directory.string(), error.message()));
  }
  std::vector<nlohmann::json> items(static_cast<std::size_t>(options.pairs));
  ProgressBar progress("generate", options.pairs, options.show_progress ? stderr : nullptr);
  std::atomic<long long> done{0};
  std::mutex progress_mutex;
  parallel_for(options.pairs, options.threads, [&](long long i) {
    const TrainingPair pair = generator.generate(options.seed, static_cast<std::uint64_t>(i));
    const std::string name = stem(i);
    write_obj(directory / (name + "_source.obj"), pair.source);
    write_obj(directory / (name + "_reference.obj"), pair.reference);
    write_obj(directory / (name + "_target.obj"), pair.target);
    write_rig(directory / (name + "_source.rig.json"), pair.source_rig);
    write_rig(directory / (name + "_reference.rig.json"), pair.reference_rig);
    items[static_cast<std::size_t>(i)] = {
        {"index", i},
        {"source", name + "_source.obj"},
        {"reference", name + "_reference.obj"},
        {"target", name + "_target.obj"},
        {"source_rig", name + "_source.rig.json"},
        {"reference_rig", name + "_reference.rig.json"},
        {"source_parameters", parameters_json(generator.body(), pair.source_parameters)},
        {"reference_parameters", parameters_json(generator.body(), pair.reference_parameters)},
        {"native_skinning", pair.native},
    };
    const long long finished = ++done;
    const std::lock_guard<std::mutex> lock(progress_mutex);
    progress.update(finished);
  });
  progress.finish();

  const PairGeneratorOptions& generator_options = generator.options();
  nlohmann::json manifest = {
      {"format", kManifestFormat},
      {"version", kManifestVersion},
      {"protocol", options.protocol},
      {"seed", options.seed},
      {"pairs", options.pairs},
      {"body", generator.body().description()},
      {"vertices", generator.body().vertex_count()},
      {"subdivisions", generator.options().midpoint_subdivisions},
      {"units", "meters, Y up, facing +Z, feet on the rest pose's floor"},
      {"generator",
       {{"permute_vertices", generator_options.permute_vertices},
        {"input_noise", generator_options.input_noise},
        {"max_yaw_degrees", generator_options.poses.max_yaw_degrees},
        {"calm_probability", generator_options.poses.calm_probability},
        {"max_tilt_degrees", generator_options.max_tilt_degrees},
        {"turn_around_probability", generator_options.turn_around_probability},
        {"library_probability", generator_options.library_probability},
        {"library_poses", generator_options.held_out_library ? "held out" : "training"},
        {"library_pose_count", (generator_options.held_out_library ? generator.body().held_out_poses() : generator.body().pose_library()).size()},
        {"limb_recombination", generator_options.limb_recombination},
        {"anatomical_probability", generator_options.anatomical_probability},
        {"native_probability", generator_options.native_probability},
        {"bone_perturbation_degrees", generator_options.bone_perturbation_degrees},
        {"identical_pair_probability", generator_options.identical_pair_probability},
        {"same_body_probability", generator_options.same_body_probability}}},
      {"items", items},
  };
  if (generator_options.mocap_probability > 0.0 && generator_options.mocap_poses) {  // sets without motion capture keep their bytes
    manifest["generator"]["mocap_probability"] = generator_options.mocap_probability;
    manifest["generator"]["mocap_poses"] = generator_options.held_out_library ? "tuning clips" : "training clips";
    manifest["generator"]["mocap_pose_count"] = generator_options.mocap_poses->size();
  }
  const std::string text = manifest.dump(1);
  write_file_atomically(directory / "manifest.json", [&](std::ostream& stream) { stream << text << '\n'; });
}

void write_motion(const std::filesystem::path& directory, const Motion& motion) {
  std::error_code error;
  for (const char* folder : {"frames", "targets"}) std::filesystem::create_directories(directory / folder, error);
  if (error) throw IoError(fmt::format("{}: cannot create the folder ({})", directory.string(), error.message()));
  write_obj(directory / "source.obj", motion.source);
  for (std::size_t t = 0; t < motion.frames.size(); ++t) {
    const std::string name = fmt::format("{:05d}.obj", t);
    write_obj(directory / "frames" / name, motion.frames[t]);
    write_obj(directory / "targets" / name, motion.targets[t]);
  }
}

namespace {

nlohmann::json read_manifest(const std::filesystem::path& directory) {
  const std::filesystem::path path = directory / "manifest.json";
  const nlohmann::json manifest = read_json_file(path);
  if (string_field(manifest, "format") != kManifestFormat) {
    throw ParseError(fmt::format("{}: not a skinpose pair manifest", path.string()));
  }
  if (integer_field(manifest, "version") != kManifestVersion) {
    throw InvalidInputError(fmt::format("{}: manifest version {} is not supported (expected {})", path.string(), integer_field(manifest, "version"),
                                        kManifestVersion));
  }
  return manifest;
}

}  // namespace

std::vector<PairFiles> read_pair_manifest(const std::filesystem::path& directory) {
  const nlohmann::json manifest = read_manifest(directory);
  std::vector<PairFiles> pairs;
  try {
    for (const auto& item : manifest.at("items")) {
      pairs.push_back({directory / item.at("source").get<std::string>(), directory / item.at("reference").get<std::string>(),
                       directory / item.at("target").get<std::string>(), directory / item.at("source_rig").get<std::string>(),
                       directory / item.at("reference_rig").get<std::string>()});
    }
  } catch (const nlohmann::json::exception& error) {
    throw ParseError(fmt::format("{}: malformed manifest ({})", (directory / "manifest.json").string(), error.what()));
  }
  return pairs;
}

std::string read_pair_protocol(const std::filesystem::path& directory) {
  const nlohmann::json manifest = read_manifest(directory);
  return string_field(manifest, "protocol", "generated");
}

}  // namespace skinpose
