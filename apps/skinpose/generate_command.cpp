#include <memory>
#include <string>

#include <fmt/format.h>

#include "commands.h"
#include "mocap_options.h"
#include "stylised_options.h"
#include "skinpose/body/body_model.h"
#include "skinpose/data/pair_dataset.h"
#include "skinpose/data/pair_generator.h"
#include "skinpose/util/thread_count.h"
#include "skinpose/util/error.h"
#include "skinpose/util/random.h"

namespace skinpose::cli {

void add_generate_command(CLI::App& app) {
  struct Options {
    std::string out;
    int pairs = 100;
    std::uint64_t seed = 1;
    std::string body = "makehuman";
    int vertices = kDefaultNetworkVertexCount;
    bool full_resolution = false;
    float noise = 0.0f;
    float yaw = 0.0f;
    double library = 0.15;
    StylisedSettings stylised;
    MocapSettings mocap;
    int subdivisions = 0;
    int motion_frames = 0;
    std::string protocol = "generated";
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("generate", "Write a test set of (source, reference, target) pairs with ground-truth rigs");
  command->add_option("--out", options->out, "output folder (created)")->required();
  command->add_option("--pairs", options->pairs, "number of pairs")->check(CLI::Range(1, 10'000'000));
  command->add_option("--seed", options->seed, "random seed; the same seed gives identical files");
  command->add_option("--body", options->body, "makehuman, makehuman:DIR, smpl:FILE.npz, smal:FILE.npz, quadruped (the procedural animal), boxes:BODY or fine-boxes:BODY (BODY rebuilt from boxes), or artist:FILE (a skinned character, its own weights)");
  auto* vertices = command->add_option("--vertices", options->vertices, "network resolution (vertices per body)")->check(CLI::Range(100, 1'000'000));
  command->add_flag("--full-resolution", options->full_resolution, "the body model's own resolution")->excludes(vertices);
  command->add_option("--noise", options->noise, "std. dev. of Gaussian noise on source and reference vertices (meters)")->check(CLI::Range(0.0f, 0.1f));
  command->add_option("--yaw", options->yaw, "random turn of each body about the vertical, up to ± degrees")->check(CLI::Range(0.0f, 180.0f));
  command->add_option("--motion", options->motion_frames,
                      "instead of pairs: one motion of N frames (OUT/source.obj, OUT/frames/, OUT/targets/) for sequence transfer")
      ->check(CLI::Range(1, 100000));
  command->add_option("--subdivide", options->subdivisions, "midpoint-subdivide every mesh N times after generating (very fine test meshes)")
      ->check(CLI::Range(0, 3));
  auto* library = command->add_option("--library-poses", options->library, "probability of a pose from the body's pose library (MakeHuman BVH files)")
                      ->check(CLI::Range(0.0, 1.0));
  add_stylised_options(command, options->stylised);
  add_mocap_options(command, options->mocap);
  command->add_option("--protocol", options->protocol,
                      "generated (our training distribution) or native (MakeHuman's own 163-bone skinning, held-out BVH and extreme "
                      "poses, per-bone perturbations, another vertex subset; docs/training_data.md)")
      ->check(CLI::IsMember({"generated", "native"}))
      ->excludes(library);
  command->callback([options] {
    const bool native = options->protocol == "native";
    // The native protocol's meshes are another simplification than any the networks train on.
    const std::uint64_t subset_seed = native ? mix_seed(options->seed ^ 0x6e6174697665ull) | 1u : 0;
    std::shared_ptr<const BodyModel> body = open_body_model(options->body, options->full_resolution ? 0 : options->vertices, subset_seed);
    if (native && !body->has_native_skinning()) throw InvalidInputError(fmt::format("--protocol native: {} has no native rig (MakeHuman has)", body->description()));
    PairGeneratorOptions generator_options = native ? native_protocol_options() : PairGeneratorOptions{};
    generator_options.input_noise = options->noise;
    generator_options.poses.max_yaw_degrees = options->yaw;
    if (!native) generator_options.library_probability = options->library;
    set_stylised(*body, options->stylised, generator_options);
    set_mocap_poses(*body, options->mocap, generator_options);
    generator_options.midpoint_subdivisions = options->subdivisions;
    const PairGenerator generator(body, generator_options);
    if (options->motion_frames > 0) {
      write_motion(options->out, generator.generate_motion(options->seed, options->motion_frames));
      return;
    }
    PairDatasetOptions dataset;
    dataset.pairs = options->pairs;
    dataset.seed = options->seed;
    dataset.threads = requested_thread_count();
    dataset.protocol = options->protocol;
    write_pair_dataset(options->out, generator, dataset);
  });
}

}  // namespace skinpose::cli
