#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "commands.h"
#include "libtorch_commands.h"
#include "model_option.h"
#include "transfer_settings.h"
#include "skinpose/data/pair_dataset.h"
#include "skinpose/eval/cross_characters.h"
#include "skinpose/eval/evaluation.h"
#include "skinpose/eval/real_characters.h"
#include "skinpose/infer/pose_transfer.h"
#include "skinpose/io/animation.h"
#include "skinpose/io/mesh_io.h"
#include "skinpose/render/line_plot.h"
#include "skinpose/render/mesh_renderer.h"
#include "skinpose/util/error.h"
#include "skinpose/util/file_extension.h"
#include "skinpose/util/folder_listing.h"
#include "skinpose/util/json_file.h"

namespace skinpose::cli {

namespace {

/// PMD against σ for every method but identity (the source unchanged, far above the rest;
/// the title gives it).
Image noise_plot(const std::vector<EvaluationReport>& reports) {
  std::vector<PlotSeries> series;
  double identity = 0;
  for (std::size_t row = 0; row < reports.front().rows.size(); ++row) {
    const std::string& method = reports.front().rows[row].method;
    if (method == "identity") {
      identity = reports.front().rows[row].pmd * 1e4;
      continue;
    }
    PlotSeries line{method, {}, {}, series_color(static_cast<int>(series.size()))};
    for (const EvaluationReport& report : reports) {
      line.x.push_back(100.0 * report.reference_noise);
      line.y.push_back(report.rows[row].pmd * 1e4);
    }
    series.push_back(std::move(line));
  }
  PlotOptions options;
  options.title = fmt::format("PMD against reference noise, {} pairs (identity {:.0f})", reports.front().pairs, identity);
  options.x_label = "noise sigma, % of the body's height";
  options.y_label = "PMD x1e-4 m2";
  return plot_lines(series, options);
}

/// The first pair at the largest σ: the reference, the reference with its noise, the first
/// model's result, the ground truth.
Image noise_picture(const std::string& pairs, const EvaluationReport& report) {
  const PairFiles files = read_pair_manifest(pairs).front();
  const Mesh reference = read_mesh(files.reference), target = read_mesh(files.target);
  return render_panels({{&reference, {}}, {&report.first_reference, {}}, {&report.first_result, {}}, {&target, {}}});
}

/// Pairs a row each, `columns` meshes to a row, small enough that ten rows stay readable.
Image pair_rows_picture(const std::vector<Mesh>& meshes, int columns) {
  std::vector<RenderPanel> panels;
  for (const Mesh& mesh : meshes) panels.push_back({&mesh, {}});
  RenderOptions layout;
  layout.columns = columns;
  layout.panel_width = 180;
  layout.panel_height = 270;
  return render_panels(panels, layout);
}

/// The first model's worst pairs against identity, a row each: source, reference, result, truth.
Image worst_pairs_picture(const std::string& pairs, const EvaluationReport& report) {
  const auto identity = std::find_if(report.rows.begin(), report.rows.end(), [](const MethodScores& row) { return row.method == "identity"; });
  if (identity == report.rows.end() || report.results.size() != static_cast<std::size_t>(report.pairs)) {
    throw InvalidInputError("eval: no per-pair results to picture");
  }
  const std::vector<PairFiles> files = read_pair_manifest(pairs);
  std::vector<Mesh> meshes;
  const std::vector<std::size_t> worst = worst_pairs(report.rows.front().pair_pmd, identity->pair_pmd, kWorstPairs);
  meshes.reserve(4 * worst.size());
  for (const std::size_t i : worst) {
    meshes.push_back(read_mesh(files[i].source));
    meshes.push_back(read_mesh(files[i].reference));
    meshes.push_back(meshes[meshes.size() - 2]);
    meshes.back().vertices = report.results[i];
    meshes.push_back(read_mesh(files[i].target));
  }
  return pair_rows_picture(meshes, 4);
}

/// The animated files named, a folder standing for its animated files in name order.
std::vector<std::filesystem::path> animated_files(const std::vector<std::string>& named) {
  std::vector<std::filesystem::path> files;
  for (const std::filesystem::path path : named) {
    if (!std::filesystem::is_directory(path)) {
      files.push_back(path);
      continue;
    }
    const std::vector<std::filesystem::path> inside = files_in_folder(path, is_animation_extension);
    if (inside.empty()) throw InvalidInputError(fmt::format("{}: no animated files in the folder", path.string()));
    files.insert(files.end(), inside.begin(), inside.end());
  }
  return files;
}

/// Rows of a character's picture: enough to see how it fails, few enough to read.
constexpr std::size_t kPicturedPairs = 4;

template <typename Options>
void run_real_benchmark(const Options& options) {
  RealCharacterOptions real;
  real.characters = animated_files(options.real);
  for (const std::string& model : options.models) real.models.emplace_back(model);
  real.pairs_per_character = options.real_pairs;
  real.transfer = options.settings;
  const RealCharacterReport report = evaluate_real_characters(real);
  fmt::print("{}", format_real_report(report));
  if (!options.json.empty()) write_json_file(options.json, real_report_json(report));
  if (options.picture.empty()) return;
  std::filesystem::create_directories(options.picture);
  for (std::size_t c = 0; c < report.characters.size(); ++c) {
    std::vector<RenderPanel> panels;
    const std::vector<Mesh>& meshes = report.pair_meshes[c];
    for (std::size_t i = 0; i < std::min<std::size_t>(meshes.size(), 4 * kPicturedPairs); ++i) panels.push_back({&meshes[i], {}});
    RenderOptions layout;
    layout.columns = 4;
    write_png(std::filesystem::path(options.picture) / (std::filesystem::path(report.characters[c]).stem().string() + ".png"), render_panels(panels, layout));
  }
}

/// The cross-character benchmark; with `worst`, a PNG of its ten worst pairs, a row each:
/// source, reference, result.
template <typename Options>
void run_cross_benchmark(const Options& options) {
  CrossCharacterOptions cross;
  cross.characters = animated_files(options.cross);
  for (const std::string& model : options.models) cross.models.emplace_back(model);
  cross.frames_per_reference = options.cross_frames;
  cross.transfer = options.settings;
  cross.keep_meshes = !options.worst.empty();
  const CrossCharacterReport report = evaluate_cross_characters(cross);
  fmt::print("{}", format_cross_report(report));
  if (!options.json.empty()) write_json_file(options.json, cross_report_json(report));
  if (options.worst.empty()) return;
  std::vector<Mesh> meshes;
  for (const std::size_t p : report.worst_pairs(kWorstPairs)) meshes.insert(meshes.end(), report.pair_meshes[p].begin(), report.pair_meshes[p].end());
  write_png(options.worst, pair_rows_picture(meshes, 3));
}

}  // namespace

void add_eval_command(CLI::App& app) {
  struct Options {
    std::string pairs, json;
    std::vector<std::string> models, real, cross;
    int real_pairs = 12;
    int cross_frames = 3;
    int max_pairs = -1;
    PoseTransferOptions settings;  ///< less its frames and names, set from the flags
    bool detect_facing = false;
    std::vector<double> noise_percent;
    bool noise_on_source = false;
    bool self_pairs = false;
    std::string plot, picture, worst;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("eval", std::string(libtorch_command_description("eval")));
  auto* pairs = command->add_option("--pairs", options->pairs, "folder written by `skinpose generate`");
  auto* real = command->add_option("--real", options->real,
                                   "instead of --pairs: animated characters (files, or folders of them), posed by their own animations");
  real->excludes(pairs);
  auto* cross = command->add_option("--cross", options->cross,
                                    "instead of --pairs: animated, skinned characters (files, or folders of them), each at rest posed like frames of "
                                    "the others' animations, scored by limb direction from each file's own skin (degrees)");
  cross->excludes(pairs)->excludes(real);
  command->add_option("--cross-frames", options->cross_frames, "with --cross: frames of each reference's animation, spread over it")
      ->check(CLI::Range(1, 1000));
  command->add_option("--real-pairs", options->real_pairs, "with --real: frame pairs drawn per character")->check(CLI::Range(1, 10000));
  command->add_option("--model", options->models, "model file; repeat for ablations (default: the shipped model)");
  command->add_option("--max-pairs", options->max_pairs, "use only the first N pairs")->check(CLI::Range(1, 10'000'000));
  command->add_option("--json", options->json, "also write the report as JSON");
  add_transfer_settings(command, options->settings);
  command->add_flag("--detect-facing", options->detect_facing, "as for transfer: turn round a mesh whose rig faces away");
  command->add_option("--noise", options->noise_percent, "Gaussian noise on the reference, sigma in % of its height; several (0,0.5,1,2) sweep a curve")
      ->delimiter(',')
      ->check(CLI::Range(0.0, 100.0));
  command->add_flag("--noise-on-source", options->noise_on_source, "--noise goes on the source too");
  command->add_flag("--self-pairs", options->self_pairs, "with --pairs: also pose each source like itself, and report how far it moves (mm per m of its size)");
  command->add_option("--plot", options->plot, "with --noise: a PNG of PMD against sigma");
  command->add_option("--picture", options->picture,
                      "with --noise: a PNG of the first pair at the largest sigma (reference, noisy reference, result, truth); "
                      "with --real: a folder of one PNG per character, its first four pairs (source, reference, result, truth)");
  command->add_option("--worst", options->worst,
                      "with --pairs: a PNG of the first model's ten worst pairs against identity, a row each (source, reference, result, truth); "
                      "with --cross: the same of its pairs (source, reference, result)");
  command->callback([options] {
    const int sets = (options->pairs.empty() ? 0 : 1) + (options->real.empty() ? 0 : 1) + (options->cross.empty() ? 0 : 1);
    if (sets != 1) throw InvalidInputError("eval: give one of --pairs DIR, --real FILE... or --cross FILE...");
    if (options->models.empty()) options->models.push_back(default_model_path());
    if (!options->cross.empty()) {
      if (!options->noise_percent.empty() || !options->plot.empty() || !options->picture.empty()) throw InvalidInputError("eval: --noise, --plot and --picture do not go with --cross");
      run_cross_benchmark(*options);
      return;
    }
    if (!options->real.empty()) {
      if (!options->noise_percent.empty() || !options->plot.empty() || !options->worst.empty()) throw InvalidInputError("eval: --noise, --plot and --worst go with --pairs");
      run_real_benchmark(*options);
      return;
    }
    EvaluationOptions evaluation;
    evaluation.pairs = options->pairs;
    evaluation.max_pairs = options->max_pairs;
    evaluation.transfer = options->settings;
    evaluation.transfer.source_frame.detect_facing = evaluation.transfer.reference_frame.detect_facing = options->detect_facing;
    for (const std::string& model : options->models) evaluation.models.emplace_back(model);
    evaluation.noise_on_source = options->noise_on_source;
    evaluation.self_pairs = options->self_pairs;
    evaluation.keep_results = !options->worst.empty();
    if (!options->worst.empty() && !options->noise_percent.empty()) throw InvalidInputError("eval: --worst goes without --noise");
    if ((!options->plot.empty() || !options->picture.empty()) && options->noise_percent.empty()) throw InvalidInputError("eval: --plot and --picture need --noise");
    if (options->noise_percent.empty()) {
      const EvaluationReport report = evaluate(evaluation);
      fmt::print("{}", format_report(report));
      if (!options->json.empty()) write_json_file(options->json, report_json(report));
      if (!options->worst.empty()) write_png(options->worst, worst_pairs_picture(options->pairs, report));
      return;
    }
    std::vector<double> levels;
    for (const double percent : options->noise_percent) levels.push_back(percent / 100.0);
    const std::vector<EvaluationReport> reports = evaluate_noise(evaluation, levels);
    nlohmann::json json_reports = nlohmann::json::array();
    for (const EvaluationReport& report : reports) {
      fmt::print("noise sigma {:g}% of the height{}: {}", 100.0 * report.reference_noise, options->noise_on_source ? " (source too)" : "", format_report(report));
      json_reports.push_back(report_json(report));
    }
    fmt::print("{}", format_noise_table(reports));
    if (!options->json.empty()) write_json_file(options->json, {{"format", "skinpose-eval-noise"}, {"version", 1}, {"noise_on_source", options->noise_on_source}, {"reports", json_reports}});
    if (!options->plot.empty()) write_png(options->plot, noise_plot(reports));
    if (!options->picture.empty()) {
      const auto largest = std::max_element(reports.begin(), reports.end(), [](const auto& a, const auto& b) { return a.reference_noise < b.reference_noise; });
      write_png(options->picture, noise_picture(options->pairs, *largest));
    }
  });
}

}  // namespace skinpose::cli
