#include "skinpose/eval/real_characters.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>

#include <fmt/format.h>

#include "skinpose/eval/animated_character.h"
#include "skinpose/eval/evaluation.h"
#include "skinpose/eval/metrics.h"
#include "skinpose/infer/body_plan.h"
#include "skinpose/mesh/canonical_frame.h"
#include "skinpose/nn/torch_networks.h"
#include "skinpose/util/error.h"
#include "skinpose/util/progress_bar.h"
#include "skinpose/util/fingerprint.h"
#include "skinpose/util/random.h"

namespace skinpose {

namespace {

/// RMS distance between corresponding vertices, in mm per metre of `height`.
double rms_per_height(const Vertices& predicted, const Vertices& truth, double height) {
  return 1000.0 * std::sqrt(point_mean_squared_distance(predicted, truth)) / height;
}

/// Up to `count` frame pairs (a, b), a ≠ b, each drawn once, whose poses differ by at least
/// `min_change` of the height.
std::vector<std::pair<int, int>> draw_pairs(const AnimatedCharacter& character, int count, double min_change, std::uint64_t seed) {
  const auto& frames = character.animation.frames;
  const auto n = static_cast<std::uint64_t>(frames.size());
  Random random(seed);
  std::set<std::pair<int, int>> seen;
  std::vector<std::pair<int, int>> pairs;
  for (int attempt = 0; attempt < 200 * count && static_cast<int>(pairs.size()) < count; ++attempt) {
    const auto a = static_cast<int>(random.below(n)), b = static_cast<int>(random.below(n));
    if (a == b || !seen.emplace(a, b).second) continue;
    if (rms_per_height(frames[a].vertices, frames[b].vertices, character.height) >= 1000.0 * min_change) pairs.emplace_back(a, b);
  }
  return pairs;
}

/// One count of each model's PartIntegrity, for the JSON.
std::vector<int> parts_counted(const RealPairScore& pair, int PartIntegrity::*count) {
  std::vector<int> out;
  for (const PartIntegrity& parts : pair.model_parts) out.push_back(parts.*count);
  return out;
}

}  // namespace

double RealCharacterReport::ratio(std::size_t pair, std::size_t model) const {
  const double r = pairs[pair].model_rms[model] / pairs[pair].identity_rms;
  return r * r;
}

double RealCharacterReport::geometric_mean_ratio(std::size_t model) const {
  double log_sum = 0;
  for (std::size_t p = 0; p < pairs.size(); ++p) log_sum += std::log(ratio(p, model));
  return pairs.empty() ? 0.0 : std::exp(log_sum / static_cast<double>(pairs.size()));
}

int RealCharacterReport::pairs_beating_identity(std::size_t model) const {
  int count = 0;
  for (std::size_t p = 0; p < pairs.size(); ++p) count += ratio(p, model) < 1.0 ? 1 : 0;
  return count;
}

double RealCharacterReport::mean_self_rms(std::size_t model) const {
  double sum = 0;
  for (const double rms : self_rms[model]) sum += rms;
  return self_rms[model].empty() ? 0.0 : sum / static_cast<double>(self_rms[model].size());
}

double RealCharacterReport::broken_part_share(std::size_t model) const {
  double broken = 0, parts = 0;
  for (const RealPairScore& pair : pairs) broken += pair.model_parts[model].broken, parts += pair.model_parts[model].parts;
  return parts > 0 ? broken / parts : 0.0;
}

RealCharacterReport evaluate_real_characters(const RealCharacterOptions& options) {
  if (options.models.empty()) throw InvalidInputError("eval --real: no model given");
  if (options.characters.empty()) throw InvalidInputError("eval --real: no character given");
  std::vector<std::unique_ptr<PoseNetworks>> models;
  RealCharacterReport report;
  for (const auto& path : options.models) {
    models.push_back(open_networks(path));
    report.models.push_back(model_label(path));
  }
  report.self_rms.assign(models.size(), {});

  std::vector<AnimatedCharacter> characters;
  std::vector<std::vector<std::pair<int, int>>> pairs;
  long long work = 0;
  for (std::size_t c = 0; c < options.characters.size(); ++c) {
    characters.push_back(load_animated_character(options.characters[c], options.frames_per_second, body_plan(models.front()->config().skeleton)));
    report.characters.push_back(characters.back().name);
    // Seeded by the file's name, so a character's pairs do not change with what else is scored.
    const std::string file_name = options.characters[c].filename().string();
    Fingerprint name;
    name.add(file_name.data(), file_name.size());
    pairs.push_back(draw_pairs(characters.back(), options.pairs_per_character, options.min_change, item_seed(options.seed, name.value())));
    if (pairs.back().empty()) {
      throw InvalidInputError(fmt::format("{}: no two frames of its animation differ by {:g} % of its height", options.characters[c].string(),
                                          100 * options.min_change));
    }
    work += static_cast<long long>((pairs.back().size() + 1) * models.size());
  }

  ProgressBar progress("transfers", work, options.show_progress ? stderr : nullptr);
  long long done = 0;
  for (std::size_t c = 0; c < characters.size(); ++c) {
    const AnimatedCharacter& character = characters[c];
    const auto& frames = character.animation.frames;
    PoseTransferOptions transfer = options.transfer;
    transfer.source_frame = transfer.reference_frame = character.frame;
    transfer.source_name = transfer.reference_name = options.characters[c].string();
    for (std::size_t p = 0; p < pairs[c].size(); ++p) {
      const auto [a, b] = pairs[c][p];
      RealPairScore score;
      score.character = static_cast<int>(c);
      score.source_time = character.animation.times[a];
      score.reference_time = character.animation.times[b];
      score.identity_rms = rms_per_height(frames[a].vertices, frames[b].vertices, character.height);
      for (std::size_t m = 0; m < models.size(); ++m) {
        const PoseTransferResult result = transfer_pose(*models[m], frames[a], frames[b], transfer);
        score.model_rms.push_back(rms_per_height(result.posed.vertices, frames[b].vertices, character.height));
        score.model_parts.push_back(part_integrity(frames[a], result.posed.vertices, frames[b].vertices, character.height));
        if (m == 0) {
          if (p == 0) report.pair_meshes.emplace_back();
          std::vector<Mesh>& meshes = report.pair_meshes.back();
          meshes.push_back(to_canonical(result.source_frame, frames[a]));
          meshes.push_back(to_canonical(result.reference_frame, frames[b]));
          meshes.push_back(to_canonical(result.source_frame, result.posed));
          meshes.push_back(to_canonical(result.source_frame, frames[b]));
        }
        progress.update(++done, character.name);
      }
      report.pairs.push_back(std::move(score));
    }
    const Mesh& self = frames[pairs[c].front().first];
    for (std::size_t m = 0; m < models.size(); ++m) {
      report.self_rms[m].push_back(rms_per_height(transfer_pose(*models[m], self, self, transfer).posed.vertices, self.vertices, character.height));
      progress.update(++done, character.name);
    }
  }
  progress.finish();
  return report;
}

std::string format_real_report(const RealCharacterReport& report) {
  std::string out = fmt::format("{:<28} {:<30} {:>5} {:>7} {:>10} {:>9} {:>9} {:>6} {:>7}\n", "character", "model", "pairs", "beat id", "PMD/id gm",
                                "RMS mm/m", "self mm/m", "parts", "broken");
  // `parts`: as the character has them (the same in every pair), or "-" for several characters.
  const auto row = [&](const std::string& character, std::size_t m, const std::vector<std::size_t>& rows, double self, const std::string& parts) {
    double log_sum = 0, rms = 0, broken = 0, scored = 0;
    int beat = 0;
    for (const std::size_t p : rows) {
      log_sum += std::log(report.ratio(p, m));
      rms += report.pairs[p].model_rms[m];
      beat += report.ratio(p, m) < 1.0 ? 1 : 0;
      broken += report.pairs[p].model_parts[m].broken;
      scored += report.pairs[p].model_parts[m].parts;
    }
    const double n = static_cast<double>(rows.size());
    out += fmt::format("{:<28} {:<30} {:>5} {:>7} {:>10.3f} {:>9.1f} {:>9.1f} {:>6} {:>6.1f}%\n", character, report.models[m], rows.size(), beat,
                       std::exp(log_sum / n), rms / n, self, parts, 100 * broken / scored);
  };
  std::vector<std::size_t> all;
  for (std::size_t c = 0; c < report.characters.size(); ++c) {
    std::vector<std::size_t> rows;
    double identity = 0;
    for (std::size_t p = 0; p < report.pairs.size(); ++p) {
      if (report.pairs[p].character == static_cast<int>(c)) rows.push_back(p), all.push_back(p), identity += report.pairs[p].identity_rms;
    }
    const std::string parts = std::to_string(report.pairs[rows.front()].model_parts.front().parts);
    for (std::size_t m = 0; m < report.models.size(); ++m) row(report.characters[c], m, rows, report.self_rms[m][c], parts);
    out += fmt::format("{:<28} {:<30} {:>5} {:>7} {:>10.3f} {:>9.1f} {:>9} {:>6} {:>7}\n", report.characters[c], "identity", rows.size(), "-", 1.0,
                       identity / static_cast<double>(rows.size()), "0.0", parts, "0.0%");
  }
  for (std::size_t m = 0; m < report.models.size(); ++m) {
    row(fmt::format("all {} characters", report.characters.size()), m, all, report.mean_self_rms(m), "-");
  }
  return out;
}

nlohmann::json real_report_json(const RealCharacterReport& report) {
  nlohmann::json pairs = nlohmann::json::array();
  for (const RealPairScore& pair : report.pairs) {
    pairs.push_back({{"character", report.characters[static_cast<std::size_t>(pair.character)]},
                     {"source_time", pair.source_time},
                     {"reference_time", pair.reference_time},
                     {"identity_rms_mm_per_m", pair.identity_rms},
                     {"model_rms_mm_per_m", pair.model_rms},
                     {"parts", pair.model_parts.empty() ? 0 : pair.model_parts.front().parts},
                     {"model_parts_torn", parts_counted(pair, &PartIntegrity::torn)},
                     {"model_parts_apart", parts_counted(pair, &PartIntegrity::apart)},
                     {"edges", pair.model_parts.empty() ? 0 : pair.model_parts.front().edges},
                     {"model_torn_edges", parts_counted(pair, &PartIntegrity::torn_edges)}});
  }
  nlohmann::json models = nlohmann::json::array();
  for (std::size_t m = 0; m < report.models.size(); ++m) {
    models.push_back({{"model", report.models[m]},
                      {"geometric_mean_pmd_over_identity", report.geometric_mean_ratio(m)},
                      {"pairs_beating_identity", report.pairs_beating_identity(m)},
                      {"self_rms_mm_per_m", report.self_rms[m]},
                      {"mean_self_rms_mm_per_m", report.mean_self_rms(m)},
                      {"broken_part_share", report.broken_part_share(m)}});
  }
  return {{"format", "skinpose-eval-real"}, {"version", 1}, {"characters", report.characters}, {"models", models}, {"pairs", pairs}};
}

}  // namespace skinpose
