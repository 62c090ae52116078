#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "skinpose/render/line_plot.h"
#include "skinpose/util/error.h"

namespace skinpose::cli {

namespace {

/// One log's `key` against its step: training lines of `stage` (0: every stage, steps laid
/// end to end), or validation lines where `key` names a validation field such as
/// "native.joint_error_mm".
PlotSeries logged_series(const std::string& path, const std::string& key, int stage, bool validation) {
  std::ifstream stream(path);
  if (!stream) throw IoError(fmt::format("{}: cannot open the training log", path));
  PlotSeries series;
  // Logs of different runs share file names (rig.pt.log.jsonl): the folder tells them apart.
  const std::filesystem::path file(path);
  series.name = (file.parent_path().filename() / file.filename()).string();
  const nlohmann::json::json_pointer pointer("/" + [&] {
    std::string p = key;
    for (char& c : p) c = c == '.' ? '/' : c;
    return p;
  }());
  long long line_number = 0;
  long long offset = 0, last_step = 0, last_stage = -1;
  for (std::string line; std::getline(stream, line);) {
    ++line_number;
    if (line.empty()) continue;
    nlohmann::json json;
    try {
      json = nlohmann::json::parse(line);
    } catch (const nlohmann::json::exception&) {
      throw ParseError(fmt::format("{}:{}: not a JSON line", path, line_number));
    }
    if (json.contains("validation") != validation || !json.contains("step") || !json.contains("stage")) continue;
    const long long line_stage = json["stage"].get<long long>(), step = json["step"].get<long long>();
    if (stage != 0 && line_stage != stage) continue;
    if (line_stage != last_stage && last_stage >= 0) offset += last_step;  // the next stage starts where this one ended
    last_stage = line_stage, last_step = step;
    if (!json.contains(pointer) || !json[pointer].is_number()) continue;
    series.x.push_back(static_cast<double>(offset + step));
    series.y.push_back(json[pointer].get<double>());
  }
  if (series.x.empty()) throw InvalidInputError(fmt::format("{}: no {} line has '{}'", path, validation ? "validation" : "training", key));
  return series;
}

/// A centred moving average over `window` points, so noisy step losses read as a curve.
void smooth(PlotSeries& series, int window) {
  if (window <= 1) return;
  std::vector<double> smoothed(series.y.size());
  const auto n = static_cast<long long>(series.y.size());
  for (long long i = 0; i < n; ++i) {
    const long long from = std::max(0LL, i - window / 2), to = std::min(n, i + window / 2 + 1);
    double sum = 0;
    for (long long j = from; j < to; ++j) sum += series.y[static_cast<std::size_t>(j)];
    smoothed[static_cast<std::size_t>(i)] = sum / static_cast<double>(to - from);
  }
  series.y = std::move(smoothed);
}

}  // namespace

void add_plot_command(CLI::App& app) {
  struct Options {
    std::vector<std::string> logs;
    std::string out, key = "loss", title;
    int stage = 0;
    int smooth = 1;
    bool validation = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("plot", "Draw training logs (OUT.log.jsonl of `skinpose train`) as curves in a PNG, one per log");
  command->add_option("logs", options->logs, "training logs")->required();
  command->add_option("-o,--out", options->out, "output .png")->required();
  command->add_option("--key", options->key, "the logged value: loss, weights, joints, vertices, edges; with --validation e.g. pmd_1e4, native.joint_error_mm");
  command->add_option("--stage", options->stage, "only this stage's lines (default: all, end to end)")->check(CLI::Range(0, 3));
  command->add_flag("--validation", options->validation, "plot the validation lines instead of the training steps");
  command->add_option("--smooth", options->smooth, "moving average over this many points")->check(CLI::Range(1, 100'000));
  command->add_option("--title", options->title, "title above the plot");
  command->callback([options] {
    std::vector<PlotSeries> series;
    for (const std::string& log : options->logs) {
      series.push_back(logged_series(log, options->key, options->stage, options->validation));
      smooth(series.back(), options->smooth);
      series.back().color = series_color(static_cast<int>(series.size()) - 1);
    }
    PlotOptions plot;
    plot.title = options->title.empty() ? options->key : options->title;
    plot.x_label = "step";
    plot.y_label = options->smooth > 1 ? fmt::format("{} (mean of {})", options->key, options->smooth) : options->key;
    write_png(options->out, plot_lines(series, plot));
  });
}

}  // namespace skinpose::cli
