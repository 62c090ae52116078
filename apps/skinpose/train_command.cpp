#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "commands.h"
#include "libtorch_commands.h"
#include "mocap_options.h"
#include "stylised_options.h"
#include "skinpose/rig/skeleton.h"
#include "skinpose/forward/model_file.h"
#include "skinpose/train/data_parallel.h"
#include "skinpose/train/trainer.h"
#include "skinpose/train/training_recipe.h"
#include "skinpose/util/error.h"

namespace skinpose::cli {

namespace {

/// The recipe's flags, each bound to its field. With `--recipe MODEL`, a field whose flag was
/// not given takes the value the model recorded.
class RecipeFlags {
 public:
  explicit RecipeFlags(TrainingRecipe& recipe) : recipe_(recipe) {}

  template <typename T>
  CLI::Option* add(CLI::App* command, const std::string& flag, T TrainingRecipe::*field, const std::string& help) {
    return track(command->add_option(flag, recipe_.*field, help), [field](const TrainingRecipe& from, TrainingRecipe& to) { to.*field = from.*field; });
  }
  CLI::Option* track(CLI::Option* option, std::function<void(const TrainingRecipe&, TrainingRecipe&)> copy) {
    fields_.emplace_back(option, std::move(copy));
    return option;
  }
  void fill_unset(const TrainingRecipe& recorded) const {
    for (const auto& [option, copy] : fields_) {
      if (option->count() == 0) copy(recorded, recipe_);
    }
  }
  /// Whether the flag bound to `option` was given.
  static bool given(const CLI::Option* option) { return option->count() > 0; }

 private:
  TrainingRecipe& recipe_;
  std::vector<std::pair<CLI::Option*, std::function<void(const TrainingRecipe&, TrainingRecipe&)>>> fields_;
};

/// Returns --vertices, which a record from before 22 Dec lacks.
CLI::Option* add_recipe_flags(CLI::App* command, RecipeFlags& flags, TrainingRecipe& recipe) {
  flags.add(command, "--body", &TrainingRecipe::body,
            "makehuman, makehuman:DIR, smpl:FILE.npz, smal:FILE.npz, quadruped (the procedural animal), or boxes:BODY or fine-boxes:BODY (BODY rebuilt from boxes)");
  CLI::Option* vertices = flags.add(command, "--vertices", &TrainingRecipe::vertices, "network resolution")->check(CLI::Range(100, 100'000));
  flags.add(command, "--noise", &TrainingRecipe::noise, "Gaussian noise on input vertices (meters)")->check(CLI::Range(0.0f, 0.05f));
  flags.add(command, "--subsets", &TrainingRecipe::subsets, "train on this many random vertex subsets per body (1: the network's own only)")->check(CLI::Range(1, 64));
  flags.add(command, "--subset-vertices", &TrainingRecipe::subset_vertices, "MIN MAX: the vertex counts of --subsets")->expected(2)->check(CLI::Range(100, 13380));
  flags.add(command, "--library-poses", &TrainingRecipe::library_poses, "probability of a pose from the training BVH library")->check(CLI::Range(0.0, 1.0));
  flags.add(command, "--recombine", &TrainingRecipe::recombine, "probability that a library pose takes limbs from other poses")->check(CLI::Range(0.0, 1.0));
  flags.add(command, "--anatomical", &TrainingRecipe::anatomical, "probability of an extreme anatomical pose (sitting, kneeling, crouching, ...)")
      ->check(CLI::Range(0.0, 1.0));
  flags.add(command, "--native-skinning", &TrainingRecipe::native_skinning, "probability of a pair posed by MakeHuman's own 163-bone skinning")
      ->check(CLI::Range(0.0, 1.0));
  flags.add(command, "--bone-perturbation", &TrainingRecipe::bone_perturbation_degrees, "natively posed pairs: random turn of every bone, up to degrees")
      ->check(CLI::Range(0.0f, 45.0f));
  flags.add(command, "--self-pairs", &TrainingRecipe::self_pairs, "probability of reference = source, and again of the source's body in another pose")
      ->check(CLI::Range(0.0, 0.5));
  flags.add(command, "--yaw", &TrainingRecipe::yaw_degrees, "random turn of every body about the vertical, up to ± degrees")->check(CLI::Range(0.0f, 180.0f));
  flags.add(command, "--tilt", &TrainingRecipe::tilt_degrees, "random tilt of every body about a horizontal axis, up to ± degrees")->check(CLI::Range(0.0f, 45.0f));
  flags.add(command, "--turn-around", &TrainingRecipe::turn_around, "probability that a body is turned round 180° about the vertical (faces away)")
      ->check(CLI::Range(0.0, 1.0));
  const auto stylised = add_stylised_options(command, recipe.stylised);
  flags.track(stylised[0], [](const TrainingRecipe& from, TrainingRecipe& to) { to.stylised.probability = from.stylised.probability; });
  flags.track(stylised[1], [](const TrainingRecipe& from, TrainingRecipe& to) { to.stylised.max_scale = from.stylised.max_scale; });
  flags.track(stylised[2], [](const TrainingRecipe& from, TrainingRecipe& to) { to.stylised.max_thickness = from.stylised.max_thickness; });
  flags.track(add_mocap_options(command, recipe.mocap), [](const TrainingRecipe& from, TrainingRecipe& to) { to.mocap.probability = from.mocap.probability; });
  flags.add(command, "--box-figures", &TrainingRecipe::box_figures,
            "share of the training batches drawn from bodies rebuilt from boxes (game characters), coarse and fine alike, never restyled")
      ->check(CLI::Range(0.0, 0.9));
  flags.add(command, "--low-poly", &TrainingRecipe::low_poly,
            "share of the training batches drawn from low-poly bodies (150, 300 and 450 vertices, midpoint-subdivided once, as a low-poly file reaches the networks)")
      ->check(CLI::Range(0.0, 0.9));
  flags.add(command, "--artist-characters", &TrainingRecipe::artist_characters,
            "share of the training batches drawn from artist-skinned characters (--artist-folder), posed by their own weights read as our joints")
      ->check(CLI::Range(0.0, 0.9));
  command->add_option("--artist-folder", recipe.artist_folder,
                      "a folder of skinned character meshes whose skeletons name a person's limbs (scripts/zero_ad_actors.sh gathers 0 A.D.'s); the benchmarks' people are left out");
  return vertices;
}

}  // namespace

void add_train_command(CLI::App& app) {
  struct Options {
    TrainOptions train;
    TrainingRecipe recipe;
    std::unique_ptr<RecipeFlags> recipe_flags;
    CLI::Option* vertices = nullptr;
    std::string out, init, init_rigging, init_shared, recipe_from;
    std::string stage = "all";
    long long steps = 10000;
    std::string transfer_prior = "source";
    AblationSwitches ablation;
    int world_size = -1, rank = -1, dist_timeout = 600;
    std::string dist_init;
  };
  auto options = std::make_shared<Options>();
  options->recipe_flags = std::make_unique<RecipeFlags>(options->recipe);
  TrainOptions& train_options = options->train;
  CLI::App* command = app.add_subcommand("train", std::string(libtorch_command_description("train")));
  command->add_option("--out", options->out, "model file to write (checkpoints and a JSONL log go beside it)")->required();
  command->add_option("--stage", options->stage, "1, 2, 3 or all")->check(CLI::IsMember({"1", "2", "3", "all"}));
  command->add_option("--steps", options->steps, "steps of the stage; with --stage all, split 30/50/20 over the three")->check(CLI::Range(1LL, 100'000'000LL));
  command->add_option("--batch", train_options.batch, "pairs per step")->check(CLI::Range(1, 1024));
  command->add_flag("--resume", train_options.resume, "continue exactly from OUT.ckpt");
  command->add_option("--init", options->init, "start from this model's weights (e.g. stage 1's result for --stage 2)");
  command->add_option("--device", train_options.device, "cpu or cuda")->check(CLI::IsMember({"cpu", "cuda"}));
  command->add_option("--recipe", options->recipe_from,
                      "train on the data this model file recorded (its body, subsets, poses and kinds of bodies); flags given here override it");
  options->vertices = add_recipe_flags(command, *options->recipe_flags, options->recipe);
  command->add_option("--seed", train_options.seed, "seed of the training and validation pairs");
  command->add_option("--validation-seed", train_options.validation_seed, "seed of the validation pairs alone (default: from --seed)");
  command->add_option("--validate-every", train_options.validate_every, "steps between validations and checkpoints")->check(CLI::Range(1LL, 1'000'000LL));
  command->add_option("--validation-pairs", train_options.validation_pairs, "size of the fixed validation set")->check(CLI::Range(1, 10'000));
  command->add_option("--init-rigging", options->init_rigging, "start only the rigging net from this model (e.g. a stage-1 result)");
  command->add_option("--init-shared", options->init_shared,
                      "start every weight that fits from this model, which may have another skeleton (e.g. the human model for an animal one)");
  command->add_option("--transfer-prior", options->transfer_prior, "source (eq. 14 as a displacement) or skeleton_lbs (ours: a correction to skeleton LBS)")
      ->check(CLI::IsMember({"source", "skeleton_lbs"}));
  command->add_option("--stop-after", train_options.stop_after, "end this run after N steps (checkpointed; --resume continues)")->check(CLI::Range(1LL, 100'000'000LL));
  command->add_option("--lr-scale", train_options.learning_rate_scale, "multiplies the paper's learning rate of every stage")->check(CLI::Range(1e-3, 1e3));
  command->add_option("--warmup", train_options.warmup_steps, "steps of linear learning-rate warm-up at each stage's start (for fine-tuning; default 0)")
      ->check(CLI::Range(0LL, 100'000'000LL));
  command->add_option("--world-size", options->world_size, "processes of a data-parallel run (default: WORLD_SIZE or SLURM_NTASKS, else 1)")
      ->check(CLI::Range(1, 65536));
  command->add_option("--rank", options->rank, "this process's rank, 0 to world size - 1 (default: RANK or SLURM_PROCID, else 0)")->check(CLI::Range(0, 65535));
  command->add_option("--dist-init", options->dist_init, "where the ranks meet: tcp://HOST:PORT (rank 0 listens) or file://PATH (default: MASTER_ADDR, MASTER_PORT)");
  command->add_option("--dist-timeout", options->dist_timeout, "seconds a rank waits for the others before it fails (rendezvous and every step)")
      ->check(CLI::Range(1, 86400));
  command->add_option("--check-replicas-every", train_options.replica_check_every, "steps between checks that all ranks hold the same weights (default: at each validation)")
      ->check(CLI::Range(1LL, 1'000'000LL));
  command->add_flag("--paper-weight-loss", train_options.paper_weight_loss, "eq. (17) alone, without our dense support term");
  command->add_flag("--gt-topk-index", train_options.ground_truth_top_k, "the paper's GTidx: while the rig trains, Sparse-Softmax keeps the true weights' top k");
  command->add_flag("--plain-softmax", options->ablation.plain_softmax, "ablation N(S): softmax instead of Sparse-Softmax");
  command->add_flag("--cross-entropy", options->ablation.cross_entropy, "ablation N(K): cross-entropy weight loss instead of KL");
  command->add_flag("--all-ones-weights", options->ablation.all_ones_weights, "ablation N(W): all-ones weights in the transfer branch");
  command->callback([options] {
    // The ranks meet first: a bad address or a missing rank fails before the data is made.
    DistributedOptions distributed = distributed_options_from_environment(options->world_size, options->rank, options->dist_init);
    distributed.timeout = std::chrono::seconds(options->dist_timeout);
    distributed.device = options->train.device;
    std::unique_ptr<DataParallel> parallel;
    if (distributed.distributed()) parallel = std::make_unique<DataParallel>(distributed);
    if (!options->recipe_from.empty()) {
      const ModelFile recorded = read_model_file(options->recipe_from);
      const nlohmann::json data = recorded.metadata.value("data", nlohmann::json());
      if (data.is_object() && !data.contains("vertices") && !RecipeFlags::given(options->vertices)) {
        throw InvalidInputError(fmt::format("{}: its recipe does not record the resolution asked for (models before 22 Dec); give --vertices (its network has {})",
                                            options->recipe_from, recorded.config.network_vertices));
      }
      options->recipe_flags->fill_unset(recipe_from_json(data, options->recipe_from));
    }
    const RecipeData recipe = make_training_data(options->recipe, options->train.seed, options->train.validation_seed);
    TrainOptions train_options = options->train;
    train_options.out = options->out;
    train_options.init = options->init;
    train_options.init_rigging = options->init_rigging;
    train_options.init_shared = options->init_shared;
    train_options.stages = options->stage == "all" ? std::vector<int>{1, 2, 3} : std::vector<int>{std::stoi(options->stage)};
    train_options.steps = options->stage == "all" ? split_over_stages(options->steps) : std::vector<long long>{options->steps};
    train_options.network = NetworkConfig::standard(recipe.body->skeleton());
    train_options.network.network_vertices = recipe.body->vertex_count();
    train_options.network.ablation = options->ablation;
    train_options.network.transfer_prior = options->transfer_prior;
    train_options.data_description = recipe_json(options->recipe, recipe.body->description());
    train_options.parallel = parallel.get();
    const Validation result = train(train_options, recipe.data);
    if (parallel && !parallel->leader()) return;  // rank 0 reports
    for (const auto& [name, v] : {std::pair{"generated", result.generated}, std::pair{"native", result.native}}) {
      if (std::string(name) == "native" && !result.has_native) continue;
      fmt::print("{}: {} validation PMD {:.3f}e-4 (identity {:.3f}e-4), joint error {:.1f} mm, weight L1 {:.3f}\n", options->out, name,
                 v.pmd * 1e4, v.identity_pmd * 1e4, v.joint_error_mm, v.weight_l1);
    }
  });
}

}  // namespace skinpose::cli
