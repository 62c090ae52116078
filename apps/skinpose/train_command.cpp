#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "libtorch_commands.h"
#include "mocap_options.h"
#include "stylised_options.h"
#include "skinpose/body/body_model.h"
#include "skinpose/body/box_figure.h"
#include "skinpose/body/skeleton.h"
#include "skinpose/data/pair_generator.h"
#include "skinpose/train/data_parallel.h"
#include "skinpose/train/trainer.h"
#include "skinpose/util/error.h"
#include "skinpose/util/random.h"

namespace skinpose::cli {

void add_train_command(CLI::App& app) {
  struct Options {
    std::string out;
    std::string stage = "all";
    long long steps = 10000;
    int batch = 4;
    bool resume = false;
    std::string init;
    std::string device = "cpu";
    std::string body = "makehuman";
    int vertices = kDefaultNetworkVertexCount;
    std::uint64_t seed = 1;
    std::uint64_t validation_seed = 0;
    float noise = 0.002f;
    long long validate_every = 250;
    int validation_pairs = 16;
    AblationSwitches ablation;
    double learning_rate_scale = 1.0;
    long long warmup = 0;
    std::string init_rigging;
    std::string init_shared;
    std::string transfer_prior = "source";
    long long stop_after = -1;
    bool paper_weight_loss = false;
    bool gt_top_k_index = false;
    // The data (docs/training_data.md, "Training on the task"); defaults are the seed's generator.
    int subsets = 1;
    std::vector<int> subset_vertices = {700, 1500};
    double library = 0.15;
    double recombination = 0.0;
    double anatomical = 0.0;
    double native = 0.0;
    float bone_perturbation = 8.0f;
    double self_pairs = 0.0;
    float yaw = 0.0f;
    float tilt = 0.0f;
    double turn_around = 0.0;
    StylisedFlags stylised;
    MocapFlags mocap;
    double box_figures = 0.0;
    double low_poly = 0.0;
    // Data-parallel training (docs/distributed_training.md); unset: from the environment.
    int world_size = -1;
    int rank = -1;
    std::string dist_init;
    int dist_timeout = 600;
    long long replica_check_every = 0;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("train", std::string(libtorch_command_description("train")));
  command->add_option("--out", options->out, "model file to write (checkpoints and a JSONL log go beside it)")->required();
  command->add_option("--stage", options->stage, "1, 2, 3 or all")->check(CLI::IsMember({"1", "2", "3", "all"}));
  command->add_option("--steps", options->steps, "steps of the stage; with --stage all, split 30/50/20 over the three")->check(CLI::Range(1LL, 100'000'000LL));
  command->add_option("--batch", options->batch, "pairs per step")->check(CLI::Range(1, 1024));
  command->add_flag("--resume", options->resume, "continue exactly from OUT.ckpt");
  command->add_option("--init", options->init, "start from this model's weights (e.g. stage 1's result for --stage 2)");
  command->add_option("--device", options->device, "cpu or cuda")->check(CLI::IsMember({"cpu", "cuda"}));
  command->add_option("--body", options->body, "makehuman, makehuman:DIR, smpl:FILE.npz, smal:FILE.npz, quadruped (the procedural animal), or boxes:BODY or fine-boxes:BODY (BODY rebuilt from boxes)");
  command->add_option("--vertices", options->vertices, "network resolution")->check(CLI::Range(100, 100'000));
  command->add_option("--seed", options->seed, "seed of the training and validation pairs");
  command->add_option("--validation-seed", options->validation_seed, "seed of the validation pairs alone (default: from --seed)");
  command->add_option("--noise", options->noise, "Gaussian noise on input vertices (meters)")->check(CLI::Range(0.0f, 0.05f));
  command->add_option("--validate-every", options->validate_every, "steps between validations and checkpoints")->check(CLI::Range(1LL, 1'000'000LL));
  command->add_option("--validation-pairs", options->validation_pairs, "size of the fixed validation set")->check(CLI::Range(1, 10'000));
  command->add_option("--init-rigging", options->init_rigging, "start only the rigging net from this model (e.g. a stage-1 result)");
  command->add_option("--init-shared", options->init_shared,
                      "start every weight that fits from this model, which may have another skeleton (e.g. the human model for an animal one)");
  command->add_option("--transfer-prior", options->transfer_prior, "source (eq. 14 as a displacement) or skeleton_lbs (ours: a correction to skeleton LBS)")
      ->check(CLI::IsMember({"source", "skeleton_lbs"}));
  command->add_option("--stop-after", options->stop_after, "end this run after N steps (checkpointed; --resume continues)")->check(CLI::Range(1LL, 100'000'000LL));
  command->add_option("--lr-scale", options->learning_rate_scale, "multiplies the paper's learning rate of every stage")->check(CLI::Range(1e-3, 1e3));
  command->add_option("--warmup", options->warmup, "steps of linear learning-rate warm-up at each stage's start (for fine-tuning; default 0)")
      ->check(CLI::Range(0LL, 100'000'000LL));
  command->add_option("--subsets", options->subsets, "train on this many random vertex subsets per body (1: the network's own only)")
      ->check(CLI::Range(1, 64));
  command->add_option("--subset-vertices", options->subset_vertices, "MIN MAX: the vertex counts of --subsets")->expected(2)->check(CLI::Range(100, 13380));
  command->add_option("--library-poses", options->library, "probability of a pose from the training BVH library")->check(CLI::Range(0.0, 1.0));
  command->add_option("--recombine", options->recombination, "probability that a library pose takes limbs from other poses")->check(CLI::Range(0.0, 1.0));
  command->add_option("--anatomical", options->anatomical, "probability of an extreme anatomical pose (sitting, kneeling, crouching, ...)")
      ->check(CLI::Range(0.0, 1.0));
  command->add_option("--native-skinning", options->native, "probability of a pair posed by MakeHuman's own 163-bone skinning")->check(CLI::Range(0.0, 1.0));
  command->add_option("--bone-perturbation", options->bone_perturbation, "natively posed pairs: random turn of every bone, up to degrees")
      ->check(CLI::Range(0.0f, 45.0f));
  command->add_option("--self-pairs", options->self_pairs, "probability of reference = source, and again of the source's body in another pose")
      ->check(CLI::Range(0.0, 0.5));
  command->add_option("--yaw", options->yaw, "random turn of every body about the vertical, up to ± degrees")->check(CLI::Range(0.0f, 180.0f));
  command->add_option("--tilt", options->tilt, "random tilt of every body about a horizontal axis, up to ± degrees")->check(CLI::Range(0.0f, 45.0f));
  command->add_option("--turn-around", options->turn_around, "probability that a body is turned round 180° about the vertical (faces away)")
      ->check(CLI::Range(0.0, 1.0));
  add_stylised_options(command, options->stylised);
  add_mocap_options(command, options->mocap);
  command->add_option("--box-figures", options->box_figures,
                      "share of the training batches drawn from bodies rebuilt from boxes (game characters), coarse and fine alike, never restyled")
      ->check(CLI::Range(0.0, 0.9));
  command->add_option("--low-poly", options->low_poly,
                      "share of the training batches drawn from low-poly bodies (150, 300 and 450 vertices, midpoint-subdivided once, as a low-poly file reaches the networks)")
      ->check(CLI::Range(0.0, 0.9));
  command->add_option("--world-size", options->world_size, "processes of a data-parallel run (default: WORLD_SIZE or SLURM_NTASKS, else 1)")
      ->check(CLI::Range(1, 65536));
  command->add_option("--rank", options->rank, "this process's rank, 0 to world size - 1 (default: RANK or SLURM_PROCID, else 0)")
      ->check(CLI::Range(0, 65535));
  command->add_option("--dist-init", options->dist_init, "where the ranks meet: tcp://HOST:PORT (rank 0 listens) or file://PATH (default: MASTER_ADDR, MASTER_PORT)");
  command->add_option("--dist-timeout", options->dist_timeout, "seconds a rank waits for the others before it fails (rendezvous and every step)")
      ->check(CLI::Range(1, 86400));
  command->add_option("--check-replicas-every", options->replica_check_every, "steps between checks that all ranks hold the same weights (default: at each validation)")
      ->check(CLI::Range(1LL, 1'000'000LL));
  command->add_flag("--paper-weight-loss", options->paper_weight_loss, "eq. (17) alone, without our dense support term");
  command->add_flag("--gt-topk-index", options->gt_top_k_index, "the paper's GTidx: while the rig trains, Sparse-Softmax keeps the true weights' top k");
  command->add_flag("--plain-softmax", options->ablation.plain_softmax, "ablation N(S): softmax instead of Sparse-Softmax");
  command->add_flag("--cross-entropy", options->ablation.cross_entropy, "ablation N(K): cross-entropy weight loss instead of KL");
  command->add_flag("--all-ones-weights", options->ablation.all_ones_weights, "ablation N(W): all-ones weights in the transfer branch");
  command->callback([options] {
    // The ranks meet first: a bad address or a missing rank fails before the data is made.
    DistributedOptions distributed = distributed_options_from_environment(options->world_size, options->rank, options->dist_init);
    distributed.timeout = std::chrono::seconds(options->dist_timeout);
    distributed.device = options->device;
    std::unique_ptr<DataParallel> parallel;
    if (distributed.distributed()) parallel = std::make_unique<DataParallel>(distributed);
    PairGeneratorOptions generator_options;
    generator_options.input_noise = options->noise;
    generator_options.library_probability = options->library;
    generator_options.limb_recombination = options->recombination;
    generator_options.anatomical_probability = options->anatomical;
    generator_options.native_probability = options->native;
    generator_options.bone_perturbation_degrees = options->bone_perturbation;
    generator_options.identical_pair_probability = options->self_pairs;
    generator_options.same_body_probability = options->self_pairs;
    generator_options.poses.max_yaw_degrees = options->yaw;
    generator_options.max_tilt_degrees = options->tilt;
    generator_options.turn_around_probability = options->turn_around;
    if (options->subset_vertices[0] > options->subset_vertices[1]) throw InvalidInputError("--subset-vertices: MIN is above MAX");
    auto body = std::shared_ptr<const BodyModel>(open_body_model(options->body, options->vertices));
    options->stylised.apply(*body, generator_options);
    options->mocap.apply(*body, generator_options);
    TrainingData data;
    data.validation = std::make_shared<const PairGenerator>(body, generator_options);
    if (options->subsets == 1) data.generators.push_back(data.validation);
    for (int s = 0; options->subsets > 1 && s < options->subsets; ++s) {
      // Vertex counts spread evenly over the range; each subset another simplification.
      const int low = options->subset_vertices[0], high = options->subset_vertices[1];
      const int vertices = low + (high - low) * s / (options->subsets - 1);
      data.generators.push_back(std::make_shared<const PairGenerator>(
          std::shared_ptr<const BodyModel>(open_body_model(options->body, vertices, mix_seed(options->seed + static_cast<std::uint64_t>(s)) | 1u)),
          generator_options));
    }
    // Box figures (body/box_figure.h): a coarse and a fine one at each end of the subsets'
    // vertex range, drawn for a share `--box-figures` of the batches.
    if (options->box_figures > 0.0) {
      if (options->body.starts_with("boxes") || options->body.starts_with("fine-boxes")) {
        throw InvalidInputError("--box-figures: --body is already made of boxes");
      }
      int index = 0;
      for (const BoxLayout layout : {BoxLayout::coarse, BoxLayout::fine}) {
        for (const int vertices : options->subset_vertices) {
          const std::string spec = fmt::format("{}:{}", box_layout_name(layout), options->body);
          const std::uint64_t subset_seed = mix_seed(options->seed + 0x626f78ull + static_cast<std::uint64_t>(index++)) | 1u;
          data.box_generators.push_back(
              std::make_shared<const PairGenerator>(std::shared_ptr<const BodyModel>(open_body_model(spec, vertices, subset_seed)), generator_options));
        }
      }
      data.box_share = options->box_figures;
    }
    // Low-poly bodies: the body simplified to a few hundred vertices, each pair then
    // subdivided once, as prepare_mesh subdivides a low-poly file (infer/facing.h).
    if (options->low_poly > 0.0) {
      if (options->box_figures + options->low_poly > 0.9) throw InvalidInputError("--box-figures and --low-poly: together at most 0.9 of the batches");
      PairGeneratorOptions low_poly_options = generator_options;
      low_poly_options.midpoint_subdivisions = 1;
      int index = 0;
      for (const int vertices : {150, 300, 450}) {
        const std::uint64_t subset_seed = mix_seed(options->seed + 0x6c6f77ull + static_cast<std::uint64_t>(index++)) | 1u;
        data.low_poly_generators.push_back(
            std::make_shared<const PairGenerator>(std::shared_ptr<const BodyModel>(open_body_model(options->body, vertices, subset_seed)), low_poly_options));
      }
      data.low_poly_share = options->low_poly;
    }
    if (body->has_native_skinning()) {
      // Tuning pairs of the native protocol at a subset of their own (never a test seed's).
      data.native_validation = std::make_shared<const PairGenerator>(
          std::shared_ptr<const BodyModel>(open_body_model(options->body, options->vertices, mix_seed((options->validation_seed != 0 ? options->validation_seed : options->seed) ^ 0x74756e65ull) | 1u)),
          native_protocol_options());
    }
    TrainOptions train_options;
    train_options.out = options->out;
    if (options->stage == "all") {
      train_options.stages = {1, 2, 3};
      const auto part = [&](double fraction) { return std::max(1LL, static_cast<long long>(std::llround(fraction * static_cast<double>(options->steps)))); };
      train_options.steps = {part(0.3), part(0.5), part(0.2)};
    } else {
      train_options.stages = {std::stoi(options->stage)};
      train_options.steps = {options->steps};
    }
    train_options.batch = options->batch;
    train_options.resume = options->resume;
    train_options.init = options->init;
    train_options.init_rigging = options->init_rigging;
    train_options.init_shared = options->init_shared;
    train_options.stop_after = options->stop_after;
    train_options.device = options->device;
    train_options.seed = options->seed;
    train_options.validation_seed = options->validation_seed;
    train_options.validate_every = options->validate_every;
    train_options.validation_pairs = options->validation_pairs;
    train_options.learning_rate_scale = options->learning_rate_scale;
    train_options.warmup_steps = options->warmup;
    train_options.paper_weight_loss = options->paper_weight_loss;
    train_options.ground_truth_top_k = options->gt_top_k_index;
    train_options.network = NetworkConfig::standard(body->skeleton());
    train_options.network.network_vertices = body->vertex_count();
    train_options.network.ablation = options->ablation;
    train_options.network.transfer_prior = options->transfer_prior;
    train_options.data_description = {{"body", body->description()},
                                      {"noise", options->noise},
                                      {"subsets", options->subsets},
                                      {"subset_vertices", options->subset_vertices},
                                      {"library_poses", options->library},
                                      {"recombine", options->recombination},
                                      {"anatomical", options->anatomical},
                                      {"native_skinning", options->native},
                                      {"bone_perturbation_degrees", options->bone_perturbation},
                                      {"self_pairs", options->self_pairs},
                                      {"yaw_degrees", options->yaw},
                                      {"tilt_degrees", options->tilt},
                                      {"turn_around", options->turn_around},
                                      {"stylised", options->stylised.probability},
                                      {"stylised_scale", options->stylised.max_scale},
                                      {"stylised_thickness", options->stylised.max_thickness},
                                      {"box_figures", options->box_figures},
                                      {"low_poly", options->low_poly},
                                      {"mocap_poses", options->mocap.probability}};
    train_options.parallel = parallel.get();
    train_options.replica_check_every = options->replica_check_every;
    const Validation result = train(train_options, data);
    if (parallel && !parallel->leader()) return;  // rank 0 reports
    for (const auto& [name, v] : {std::pair{"generated", result.generated}, std::pair{"native", result.native}}) {
      if (std::string(name) == "native" && !result.has_native) continue;
      fmt::print("{}: {} validation PMD {:.3f}e-4 (identity {:.3f}e-4), joint error {:.1f} mm, weight L1 {:.3f}\n", options->out, name,
                 v.pmd * 1e4, v.identity_pmd * 1e4, v.joint_error_mm, v.weight_l1);
    }
  });
}

}  // namespace skinpose::cli
