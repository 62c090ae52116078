#include "skinpose/eval/cross_characters.h"

#include <algorithm>
#include <memory>
#include <numeric>

#include <fmt/format.h>

#include "skinpose/eval/animated_character.h"
#include "skinpose/eval/evaluation.h"
#include "skinpose/eval/metrics.h"
#include "skinpose/mesh/canonical_frame.h"
#include "skinpose/nn/torch_networks.h"
#include "skinpose/util/error.h"
#include "skinpose/util/progress_bar.h"

namespace skinpose {

namespace {

/// A character as the benchmark uses it: its limbs at rest, in the frame every file shares.
struct LimbedCharacter {
  AnimatedCharacter file;
  LimbBindings limbs;
  Eigen::Matrix3d to_shared = Eigen::Matrix3d::Identity();  ///< file axes → Y up, +Z front
  LimbDirections rest;                                      ///< in the shared frame
};

LimbedCharacter limbed(AnimatedCharacter file, const std::filesystem::path& path) {
  LimbedCharacter character{std::move(file), {}, {}, {}};
  character.limbs = bind_limbs(character.file.rest, path.string());
  const int found = static_cast<int>(std::count_if(character.limbs.begin(), character.limbs.end(), [](const LimbBinding& l) { return !l.vertices.empty(); }));
  if (found < 2) throw InvalidInputError(fmt::format("{}: its skin's joint names give {} limbs; the benchmark needs two", path.string(), found));
  const FrameOptions& frame = character.file.frame;
  character.to_shared = rotation_to_canonical(frame.up, frame.front.value_or(default_front(frame.up))).cast<double>();
  const Vertices& rest = character.file.rest.vertices;
  character.rest = rotated(limb_directions(character.limbs, rest, rest), character.to_shared);
  return character;
}

/// (k + ½)/n of the way through the animation, for k < n.
std::vector<int> spread_frames(const AnimationFrames& animation, int count) {
  std::vector<int> frames;
  const auto n = static_cast<int>(animation.frames.size());
  for (int k = 0; k < count; ++k) {
    const int frame = std::min(n - 1, static_cast<int>((k + 0.5) * n / count));
    if (frames.empty() || frames.back() != frame) frames.push_back(frame);
  }
  return frames;
}

/// A pair's degrees under model m, or identity's for m = models.
double degrees(const CrossPairScore& pair, std::size_t model) {
  return model < pair.model_degrees.size() ? pair.model_degrees[model] : pair.identity_degrees;
}

}  // namespace

double CrossCharacterReport::mean_degrees(std::size_t model) const {
  double sum = 0;
  for (const CrossPairScore& pair : pairs) sum += degrees(pair, model);
  return pairs.empty() ? 0.0 : sum / static_cast<double>(pairs.size());
}

double CrossCharacterReport::median_degrees(std::size_t model) const {
  std::vector<double> values;
  for (const CrossPairScore& pair : pairs) values.push_back(degrees(pair, model));
  return median(std::move(values));
}

int CrossCharacterReport::pairs_beating_identity(std::size_t model) const {
  return static_cast<int>(std::count_if(pairs.begin(), pairs.end(), [&](const CrossPairScore& p) { return degrees(p, model) < p.identity_degrees; }));
}

std::vector<std::size_t> CrossCharacterReport::worst_pairs(std::size_t count) const {
  std::vector<std::size_t> order(pairs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  const auto past = [&](std::size_t p) { return pairs[p].model_degrees.front() - pairs[p].identity_degrees; };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return past(a) > past(b); });
  order.resize(std::min(count, order.size()));
  return order;
}

CrossCharacterReport evaluate_cross_characters(const CrossCharacterOptions& options) {
  if (options.models.empty()) throw InvalidInputError("eval --cross: no model given");
  if (options.characters.size() < 2) throw InvalidInputError("eval --cross: give at least two characters, each posed like the others");
  std::vector<std::unique_ptr<PoseNetworks>> models;
  CrossCharacterReport report;
  for (const auto& path : options.models) {
    models.push_back(open_networks(path));
    report.models.push_back(model_label(path));
  }
  const BodyPlan plan = body_plan(models.front()->config().skeleton);
  std::vector<LimbedCharacter> characters;
  std::vector<std::vector<int>> frames;
  for (const auto& path : options.characters) {
    characters.push_back(limbed(load_animated_character(path, options.frames_per_second, plan), path));
    report.characters.push_back(characters.back().file.name);
    report.character_limbs.emplace_back();
    for (int l = 0; l < kLimbCount; ++l) {
      if (!characters.back().limbs[static_cast<std::size_t>(l)].vertices.empty()) report.character_limbs.back().emplace_back(limb_name(static_cast<Limb>(l)));
    }
    frames.push_back(spread_frames(characters.back().file.animation, options.frames_per_reference));
  }

  long long work = 0;
  for (std::size_t r = 0; r < characters.size(); ++r) work += static_cast<long long>((characters.size() - 1) * frames[r].size() * models.size());
  ProgressBar progress("transfers", work, options.show_progress ? stderr : nullptr);
  long long done = 0;
  for (std::size_t s = 0; s < characters.size(); ++s) {
    const LimbedCharacter& source = characters[s];
    for (std::size_t r = 0; r < characters.size(); ++r) {
      if (r == s) continue;
      const LimbedCharacter& reference = characters[r];
      PoseTransferOptions transfer = options.transfer;
      transfer.source_frame = source.file.frame;
      transfer.reference_frame = reference.file.frame;
      transfer.source_name = options.characters[s].string();
      transfer.reference_name = options.characters[r].string();
      for (const int f : frames[r]) {
        const Mesh& pose = reference.file.animation.frames[static_cast<std::size_t>(f)];
        const LimbDirections wanted = rotated(limb_directions(reference.limbs, reference.file.rest.vertices, pose.vertices), reference.to_shared);
        CrossPairScore score;
        score.source = static_cast<int>(s);
        score.reference = static_cast<int>(r);
        score.reference_time = reference.file.animation.times[static_cast<std::size_t>(f)];
        const LimbAgreement identity = limb_agreement(source.rest, wanted);
        score.limbs = identity.limbs;
        score.identity_degrees = identity.degrees;
        for (std::size_t m = 0; m < models.size(); ++m) {
          const PoseTransferResult result = transfer_pose(*models[m], source.file.rest, pose, transfer);
          const LimbDirections got = rotated(limb_directions(source.limbs, source.file.rest.vertices, result.posed.vertices), source.to_shared);
          score.model_degrees.push_back(limb_agreement(got, wanted).degrees);
          if (m == 0 && options.keep_meshes) {
            report.pair_meshes.push_back({to_canonical(result.source_frame, source.file.rest), to_canonical(result.reference_frame, pose),
                                          to_canonical(result.source_frame, result.posed)});
          }
          progress.update(++done, source.file.name + " like " + reference.file.name);
        }
        if (score.limbs > 0) report.pairs.push_back(std::move(score));
      }
    }
  }
  progress.finish();
  return report;
}

std::string format_cross_report(const CrossCharacterReport& report) {
  const std::size_t identity = report.models.size();
  std::string out = fmt::format("{} characters, {} pairs: each at rest posed like frames of the others' animations; limb error in degrees\n",
                                report.characters.size(), report.pairs.size());
  for (std::size_t c = 0; c < report.characters.size(); ++c) {
    std::string limbs;
    for (const std::string& limb : report.character_limbs[c]) limbs += (limbs.empty() ? "" : ", ") + limb;
    out += fmt::format("  {}: {}\n", report.characters[c], limbs);
  }
  out += fmt::format("{:<30} {:>8} {:>8} {:>9}\n", "model", "mean", "median", "beat id");
  for (std::size_t m = 0; m <= identity; ++m) {
    out += fmt::format("{:<30} {:>8.1f} {:>8.1f} {:>9}\n", m < identity ? report.models[m] : "identity", report.mean_degrees(m), report.median_degrees(m),
                       m < identity ? fmt::format("{}/{}", report.pairs_beating_identity(m), report.pairs.size()) : "-");
  }
  // A character as source and as reference: the mean over its pairs, identity beside it.
  out += fmt::format("\n{:<28} {:<10} {:>5} {:>9} {:>9} {:>8}\n", "character", "as", "pairs", report.models.front(), "identity", "beat id");
  std::string worse;  // the characters, as source or reference, that the model leaves worse than identity on average
  for (std::size_t c = 0; c < report.characters.size(); ++c) {
    for (const bool as_source : {true, false}) {
      double model = 0, baseline = 0;
      int count = 0, beat = 0;
      for (const CrossPairScore& pair : report.pairs) {
        if ((as_source ? pair.source : pair.reference) != static_cast<int>(c)) continue;
        model += pair.model_degrees.front(), baseline += pair.identity_degrees, ++count;
        beat += pair.model_degrees.front() < pair.identity_degrees ? 1 : 0;
      }
      if (count == 0) continue;
      out += fmt::format("{:<28} {:<10} {:>5} {:>9.1f} {:>9.1f} {:>8}\n", report.characters[c], as_source ? "source" : "reference", count, model / count,
                         baseline / count, beat);
      if (model > baseline) worse += fmt::format("{}{} as {}", worse.empty() ? "" : ", ", report.characters[c], as_source ? "source" : "reference");
    }
  }
  out += fmt::format("worse than identity on average: {}\n", worse.empty() ? "none" : worse);
  out += fmt::format("\nworst pairs ({}):\n", report.models.front());
  for (const std::size_t p : report.worst_pairs(kWorstPairs)) {
    const CrossPairScore& pair = report.pairs[p];
    out += fmt::format("  {} like {} at {:.2f} s: {:.1f}° (identity {:.1f}°, {} limbs)\n", report.characters[static_cast<std::size_t>(pair.source)],
                       report.characters[static_cast<std::size_t>(pair.reference)], pair.reference_time, pair.model_degrees.front(),
                       pair.identity_degrees, pair.limbs);
  }
  return out;
}

nlohmann::json cross_report_json(const CrossCharacterReport& report) {
  nlohmann::json pairs = nlohmann::json::array();
  for (const CrossPairScore& pair : report.pairs) {
    pairs.push_back({{"source", report.characters[static_cast<std::size_t>(pair.source)]},
                     {"reference", report.characters[static_cast<std::size_t>(pair.reference)]},
                     {"reference_time", pair.reference_time},
                     {"limbs", pair.limbs},
                     {"identity_degrees", pair.identity_degrees},
                     {"model_degrees", pair.model_degrees}});
  }
  nlohmann::json models = nlohmann::json::array();
  for (std::size_t m = 0; m < report.models.size(); ++m) {
    models.push_back({{"model", report.models[m]},
                      {"mean_degrees", report.mean_degrees(m)},
                      {"median_degrees", report.median_degrees(m)},
                      {"pairs_beating_identity", report.pairs_beating_identity(m)}});
  }
  const std::size_t identity = report.models.size();
  return {{"format", "skinpose-eval-cross"},
          {"version", 1},
          {"characters", report.characters},
          {"character_limbs", report.character_limbs},
          {"identity", {{"mean_degrees", report.mean_degrees(identity)}, {"median_degrees", report.median_degrees(identity)}}},
          {"models", models},
          {"pairs", pairs}};
}

}  // namespace skinpose
