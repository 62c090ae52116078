#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "commands.h"
#include "libtorch_commands.h"
#include "model_option.h"
#include "skinpose/eval/evaluation.h"
#include "skinpose/infer/pose_transfer.h"
#include "skinpose/util/atomic_file.h"

namespace skinpose::cli {

void add_eval_command(CLI::App& app) {
  struct Options {
    std::string pairs, json;
    std::vector<std::string> models;
    int max_pairs = -1;
    int residual_smoothing = kDefaultResidualSmoothing;
    float weight_diffusion = kDefaultWeightDiffusion;
    bool detect_facing = false;
    PoseFitOptions fit = PoseFitOptions{}.with_iterations(kDefaultFitIterations);
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("eval", std::string(libtorch_command_description("eval")));
  command->add_option("--pairs", options->pairs, "folder written by `skinpose generate`")->required();
  command->add_option("--model", options->models, "model file; repeat for ablations (default: the shipped model)");
  command->add_option("--max-pairs", options->max_pairs, "use only the first N pairs")->check(CLI::Range(1, 10'000'000));
  command->add_option("--json", options->json, "also write the report as JSON");
  command->add_option("--residual-smoothing", options->residual_smoothing, "as for transfer")->check(CLI::Range(0, 10000));
  command->add_option("--weight-diffusion", options->weight_diffusion, "as for transfer")->check(CLI::Range(0.0f, 1e4f));
  command->add_flag("--detect-facing", options->detect_facing, "as for transfer: turn round a mesh whose rig faces away");
  command->add_option("--fit-iterations", options->fit.iterations, "as for transfer")->check(CLI::Range(0, 1000));
  // The fit's weights, for tuning them on tuning pairs (pose_fitting.h has their meaning).
  command->add_option("--fit-prior", options->fit.prior_weight, "weight of the fit's prior")->check(CLI::Range(0.0f, 1e6f));
  command->add_option("--fit-bones", options->fit.bone_weight, "weight of the fit's bone directions")->check(CLI::Range(0.0f, 1e6f));
  command->add_option("--fit-robust-scale", options->fit.robust_scale, "Geman-McClure scale of the fit's surface term (meters)")
      ->check(CLI::Range(1e-4f, 10.0f));
  command->add_option("--fit-accept", options->fit.accept_distance, "mean distance (meters) under which the fit's result is used")
      ->check(CLI::Range(0.0f, 10.0f));
  command->callback([options] {
    EvaluationOptions evaluation;
    evaluation.pairs = options->pairs;
    evaluation.max_pairs = options->max_pairs;
    evaluation.residual_smoothing = options->residual_smoothing;
    evaluation.weight_diffusion = options->weight_diffusion;
    evaluation.detect_facing = options->detect_facing;
    evaluation.fit = options->fit;
    if (options->models.empty()) options->models.push_back(default_model_path());
    for (const std::string& model : options->models) evaluation.models.emplace_back(model);
    const EvaluationReport report = evaluate(evaluation);
    fmt::print("{}", format_report(report));
    if (!options->json.empty()) {
      const std::string text = report_json(report).dump(1);
      write_file_atomically(options->json, [&](std::ostream& stream) { stream << text << '\n'; });
    }
  });
}

}  // namespace skinpose::cli
