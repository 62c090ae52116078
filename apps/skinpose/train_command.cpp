#include <cmath>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "skinpose/body/body_model.h"
#include "skinpose/body/skeleton.h"
#include "skinpose/data/pair_generator.h"
#include "skinpose/train/trainer.h"
#include "skinpose/util/error.h"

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
    float noise = 0.002f;
    long long validate_every = 250;
    int validation_pairs = 16;
    AblationSwitches ablation;
    double learning_rate_scale = 1.0;
    long long warmup = 0;
    std::string init_rigging;
    std::string transfer_prior = "source";
    long long stop_after = -1;
    bool paper_weight_loss = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("train", "Train the rigging and transfer networks (the seed's three stages)");
  command->add_option("--out", options->out, "model file to write (checkpoints and a JSONL log go beside it)")->required();
  command->add_option("--stage", options->stage, "1, 2, 3 or all")->check(CLI::IsMember({"1", "2", "3", "all"}));
  command->add_option("--steps", options->steps, "steps of the stage; with --stage all, split 30/50/20 over the three")->check(CLI::Range(1LL, 100'000'000LL));
  command->add_option("--batch", options->batch, "pairs per step")->check(CLI::Range(1, 1024));
  command->add_flag("--resume", options->resume, "continue exactly from OUT.ckpt");
  command->add_option("--init", options->init, "start from this model's weights (e.g. stage 1's result for --stage 2)");
  command->add_option("--device", options->device, "cpu or cuda")->check(CLI::IsMember({"cpu", "cuda"}));
  command->add_option("--body", options->body, "makehuman, makehuman:DIR or smpl:FILE.npz");
  command->add_option("--vertices", options->vertices, "network resolution")->check(CLI::Range(100, 100'000));
  command->add_option("--seed", options->seed, "seed of the training and validation pairs");
  command->add_option("--noise", options->noise, "Gaussian noise on input vertices (meters)")->check(CLI::Range(0.0f, 0.05f));
  command->add_option("--validate-every", options->validate_every, "steps between validations and checkpoints")->check(CLI::Range(1LL, 1'000'000LL));
  command->add_option("--validation-pairs", options->validation_pairs, "size of the fixed validation set")->check(CLI::Range(1, 10'000));
  command->add_option("--init-rigging", options->init_rigging, "start only the rigging net from this model (e.g. a stage-1 result)");
  command->add_option("--transfer-prior", options->transfer_prior, "source (eq. 14 as a displacement) or skeleton_lbs (ours: a correction to skeleton LBS)")
      ->check(CLI::IsMember({"source", "skeleton_lbs"}));
  command->add_option("--stop-after", options->stop_after, "end this run after N steps (checkpointed; --resume continues)")->check(CLI::Range(1LL, 100'000'000LL));
  command->add_option("--lr-scale", options->learning_rate_scale, "multiplies the paper's learning rate of every stage")->check(CLI::Range(1e-3, 1e3));
  command->add_option("--warmup", options->warmup, "steps of linear learning-rate warm-up at each stage's start (for fine-tuning; default 0)")
      ->check(CLI::Range(0LL, 100'000'000LL));
  command->add_flag("--paper-weight-loss", options->paper_weight_loss, "eq. (17) alone, without our dense support term");
  command->add_flag("--plain-softmax", options->ablation.plain_softmax, "ablation N(S): softmax instead of Sparse-Softmax");
  command->add_flag("--cross-entropy", options->ablation.cross_entropy, "ablation N(K): cross-entropy weight loss instead of KL");
  command->add_flag("--all-ones-weights", options->ablation.all_ones_weights, "ablation N(W): all-ones weights in the transfer branch");
  command->callback([options] {
    PairGeneratorOptions generator_options;
    generator_options.input_noise = options->noise;
    auto body = std::shared_ptr<const BodyModel>(open_body_model(options->body, options->vertices));
    auto generator = std::make_shared<const PairGenerator>(body, generator_options);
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
    train_options.stop_after = options->stop_after;
    train_options.device = options->device;
    train_options.seed = options->seed;
    train_options.validate_every = options->validate_every;
    train_options.validation_pairs = options->validation_pairs;
    train_options.learning_rate_scale = options->learning_rate_scale;
    train_options.warmup_steps = options->warmup;
    train_options.paper_weight_loss = options->paper_weight_loss;
    train_options.network = NetworkConfig::standard();
    train_options.network.network_vertices = body->vertex_count();
    train_options.network.ablation = options->ablation;
    train_options.network.transfer_prior = options->transfer_prior;
    train_options.data_description = {{"body", body->description()}, {"noise", options->noise}, {"library_poses", generator_options.library_probability}};
    const ValidationResult result = train(train_options, generator);
    fmt::print("{}: validation PMD {:.3f}e-4 (identity {:.3f}e-4), joint error {:.1f} mm, weight L1 {:.3f}\n", options->out, result.pmd * 1e4,
               result.identity_pmd * 1e4, result.joint_error_mm, result.weight_l1);
  });
}

}  // namespace skinpose::cli
