#include "skinpose/eval/evaluation.h"

#include <algorithm>
#include <chrono>
#include <numeric>

#include <fmt/format.h>

#include "skinpose/rig/bone_alignment.h"
#include "skinpose/data/pair_dataset.h"
#include "skinpose/eval/metrics.h"
#include "skinpose/infer/pose_transfer.h"
#include "skinpose/io/mesh_io.h"
#include "skinpose/nn/torch_networks.h"
#include "skinpose/util/error.h"
#include "skinpose/util/progress_bar.h"
#include "skinpose/util/random.h"

namespace skinpose {

namespace {

using Clock = std::chrono::steady_clock;

struct Pair {
  Mesh source, reference, target;
  Rig source_rig, reference_rig;
};

/// Sums of a method's per-pair scores; divided by the pair count at the end.
struct Accumulator {
  MethodScores sum;
  std::vector<double> pmds, torns;
  int rigged = 0;

  Accumulator() { sum.joint_error_mm = sum.weight_l1 = 0; }  // sums, not the "no rig" marker

  void add(const Vertices& predicted, const Pair& pair, double seconds, const Rig* rig) {
    pmds.push_back(point_mean_squared_distance(predicted, pair.target.vertices));
    sum.pmd += pmds.back();
    torns.push_back(torn_edge_fraction(predicted, pair.target.vertices, pair.source.triangles));
    sum.torn += torns.back();
    sum.edge_length += edge_length_error(predicted, pair.target.vertices, pair.source.triangles);
    sum.chamfer += chamfer_distance(predicted, pair.target.vertices);
    sum.max_distance += max_vertex_distance(predicted, pair.target.vertices);
    sum.seconds_per_pair += seconds;
    if (rig != nullptr) {
      sum.joint_error_mm += 1000.0 * mean_joint_error(rig->joints, pair.source_rig.joints);
      sum.weight_l1 += skinning_weight_l1(*rig, pair.source_rig);
      ++rigged;
    }
  }

  MethodScores mean(int pairs) const {
    MethodScores m = sum;
    const double n = std::max(pairs, 1);
    m.pmd /= n, m.edge_length /= n, m.chamfer /= n, m.max_distance /= n, m.seconds_per_pair /= n, m.torn /= n;
    m.median_pmd = median(pmds);
    m.pair_pmd = pmds;
    m.pair_torn = torns;
    m.joint_error_mm = rigged > 0 ? sum.joint_error_mm / rigged : -1;
    m.weight_l1 = rigged > 0 ? sum.weight_l1 / rigged : -1;
    return m;
  }
};

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

/// RMS distance of `result` from `source`, mm per metre of the source's largest extent.
double self_rms_mm_per_m(const Vertices& result, const Vertices& source) {
  const double size = (source.colwise().maxCoeff() - source.colwise().minCoeff()).maxCoeff();
  return 1000.0 * std::sqrt(point_mean_squared_distance(result, source)) / size;
}

Vertices skeleton_lbs(const Mesh& source, const Rig& source_rig, const Rig& reference_rig) {
  const Transforms transforms = bone_aligning_transforms(source_rig.joints, reference_rig.joints, source_rig.joint_parents);
  return skin_vertices(source.vertices, source_rig.vertex_joints, source_rig.vertex_weights, transforms);
}

std::string method_name(const std::filesystem::path& path, const NetworkConfig& config) {
  std::string tag;
  if (config.ablation.plain_softmax) tag += " N(S)";
  if (config.ablation.cross_entropy) tag += " N(K)";
  if (config.ablation.all_ones_weights) tag += " N(W)";
  return path.filename().string() + tag;
}

/// Generated pairs are in the networks' frame already: meters, +Y up, +Z front.
PoseTransferOptions transfer_options(const PairFiles& files, const EvaluationOptions& evaluation) {
  PoseTransferOptions options = evaluation.transfer;
  options.source_frame.meters_per_unit = options.reference_frame.meters_per_unit = 1.0f;
  options.source_name = files.source.string();
  options.reference_name = files.reference.string();
  return options;
}

/// Unit Gaussian noise per pair (the same at every σ), scaled by σ × the mesh's height.
void add_relative_noise(Mesh& mesh, double sigma, std::uint64_t seed) {
  if (sigma <= 0) return;
  const float height = mesh.vertices.col(1).maxCoeff() - mesh.vertices.col(1).minCoeff();
  Random random(seed);
  for (Eigen::Index i = 0; i < mesh.vertices.size(); ++i) mesh.vertices.data()[i] += static_cast<float>(sigma * height * random.normal());
}

constexpr std::uint64_t kReferenceNoiseSeed = 0x6e6f697365ull, kSourceNoiseSeed = 0x736f75726365ull;

}  // namespace

EvaluationReport evaluate(const EvaluationOptions& options) {
  if (options.models.empty()) throw InvalidInputError("eval: no model given");
  std::vector<PairFiles> files = read_pair_manifest(options.pairs);
  if (options.max_pairs >= 0 && static_cast<int>(files.size()) > options.max_pairs) files.resize(static_cast<std::size_t>(options.max_pairs));
  if (files.empty()) throw InvalidInputError(fmt::format("{}: the data set has no pairs", options.pairs.string()));

  std::vector<std::unique_ptr<PoseNetworks>> models;
  std::vector<std::string> names;
  for (const auto& path : options.models) {
    models.push_back(open_networks(path));
    names.push_back(method_name(path, models.back()->config()));
  }
  std::vector<Accumulator> model_rows(models.size());
  std::vector<double> self_sums(models.size(), 0.0);
  Accumulator skeleton, oracle, identity;
  EvaluationReport report;
  report.reference_noise = options.reference_noise;

  ProgressBar progress("pairs", static_cast<long long>(files.size()), options.show_progress ? stderr : nullptr);
  for (std::size_t i = 0; i < files.size(); ++i) {
    Pair pair{read_mesh(files[i].source), read_mesh(files[i].reference), read_mesh(files[i].target), read_rig(files[i].source_rig),
              read_rig(files[i].reference_rig)};
    if (pair.target.vertex_count() != pair.source.vertex_count()) {
      throw InvalidInputError(fmt::format("{}: {} vertices, the source has {}", files[i].target.string(), pair.target.vertex_count(), pair.source.vertex_count()));
    }
    for (std::size_t m = 0; m < models.size(); ++m) {
      const Skeleton& expected = models[m]->config().skeleton;
      if (pair.source_rig.joint_names != expected.joint_names() || pair.source_rig.joint_parents != expected.joint_parents()) {
        throw InvalidInputError(fmt::format("{}: its rig has {} joints, not the {} skeleton of {}", files[i].source_rig.string(), pair.source_rig.joint_count(),
                                            skeleton_description(expected), options.models[m].string()));
      }
    }
    add_relative_noise(pair.reference, options.reference_noise, item_seed(kReferenceNoiseSeed, i));
    if (options.noise_on_source) add_relative_noise(pair.source, options.reference_noise, item_seed(kSourceNoiseSeed, i));
    for (std::size_t m = 0; m < models.size(); ++m) {
      const auto start = Clock::now();
      const PoseTransferResult result = transfer_pose(*models[m], pair.source, pair.reference, transfer_options(files[i], options));
      model_rows[m].add(result.posed.vertices, pair, seconds_since(start), &result.source_rig);
      if (m == 0 && i == 0) {
        report.first_reference = pair.reference;
        report.first_result = result.posed;
      }
      if (m == 0 && options.keep_results) report.results.push_back(result.posed.vertices);
      if (m == 0) {
        const auto skeleton_start = Clock::now();
        skeleton.add(skeleton_lbs(pair.source, result.source_rig, result.reference_rig), pair, seconds_since(skeleton_start), &result.source_rig);
      }
      if (options.self_pairs) {
        PoseTransferOptions itself = transfer_options(files[i], options);
        itself.reference_name = itself.source_name;
        self_sums[m] += self_rms_mm_per_m(transfer_pose(*models[m], pair.source, pair.source, itself).posed.vertices, pair.source.vertices);
      }
    }
    const auto oracle_start = Clock::now();
    oracle.add(skeleton_lbs(pair.source, pair.source_rig, pair.reference_rig), pair, seconds_since(oracle_start), nullptr);
    identity.add(pair.source.vertices, pair, 0.0, nullptr);
    report.pair_names.push_back(std::filesystem::relative(files[i].source, options.pairs).replace_extension().generic_string());
    progress.update(static_cast<long long>(i + 1),
                    fmt::format("PMD {:.1f}e-4 (identity {:.1f}e-4)", model_rows[0].sum.pmd / static_cast<double>(i + 1) * 1e4,
                                identity.sum.pmd / static_cast<double>(i + 1) * 1e4));
  }
  progress.finish();

  report.protocol = read_pair_protocol(options.pairs);
  report.pairs = static_cast<int>(files.size());
  for (std::size_t m = 0; m < models.size(); ++m) {
    report.rows.push_back(model_rows[m].mean(report.pairs));
    report.rows.back().method = names[m];
    if (options.self_pairs) report.rows.back().self_rms_mm_per_m = self_sums[m] / report.pairs;
  }
  const auto add_row = [&](const Accumulator& a, const std::string& name) {
    report.rows.push_back(a.mean(report.pairs));
    report.rows.back().method = name;
  };
  add_row(skeleton, "N(D) skeleton LBS");
  add_row(oracle, "oracle rig + N(D)");
  add_row(identity, "identity");
  return report;
}

PairOutcomes pair_outcomes(const std::vector<double>& method, const std::vector<double>& identity) {
  if (method.size() != identity.size()) throw InvalidInputError(fmt::format("pair outcomes: {} pairs against {} of identity", method.size(), identity.size()));
  PairOutcomes out;
  out.pairs = static_cast<int>(method.size());
  for (std::size_t i = 0; i < method.size(); ++i) {
    out.within_tenth += method[i] <= identity[i] / 10 ? 1 : 0;
    out.within_third += method[i] <= identity[i] / 3 ? 1 : 0;
    out.worse += method[i] > identity[i] ? 1 : 0;
  }
  return out;
}

std::string model_label(const std::filesystem::path& path) {
  const std::string folder = path.parent_path().filename().string();
  return folder.empty() ? path.filename().string() : folder + "/" + path.filename().string();
}

std::vector<std::size_t> worst_pairs(const std::vector<double>& method, const std::vector<double>& identity, std::size_t count) {
  if (method.size() != identity.size()) throw InvalidInputError(fmt::format("worst pairs: {} pairs against {} of identity", method.size(), identity.size()));
  // A pair identity already explains (a self pair) ranks by its PMD alone, past every other.
  const auto ratio = [&](std::size_t i) { return identity[i] > 0 ? method[i] / identity[i] : (method[i] > 0 ? 1e300 : 0.0); };
  std::vector<std::size_t> order(method.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return ratio(a) > ratio(b); });
  order.resize(std::min(count, order.size()));
  return order;
}

namespace {

const MethodScores* identity_row(const EvaluationReport& report) {
  const auto found = std::find_if(report.rows.begin(), report.rows.end(), [](const MethodScores& row) { return row.method == "identity"; });
  return found == report.rows.end() ? nullptr : &*found;
}

double percent(int count, int of) { return of > 0 ? 100.0 * count / of : 0.0; }

}  // namespace

std::vector<EvaluationReport> evaluate_noise(EvaluationOptions options, const std::vector<double>& levels) {
  std::vector<EvaluationReport> reports;
  for (const double sigma : levels) {
    if (!(sigma >= 0 && sigma <= 1)) throw InvalidInputError(fmt::format("eval: noise level {} is not a fraction of the height in [0, 1]", sigma));
    options.reference_noise = sigma;
    reports.push_back(evaluate(options));
  }
  return reports;
}

std::string format_noise_table(const std::vector<EvaluationReport>& reports) {
  if (reports.empty()) return {};
  std::string out = fmt::format("PMD x1e-4 m^2 against the noise sigma (% of the body's height), {} pairs\n{:<28}", reports.front().pairs, "method");
  for (const EvaluationReport& report : reports) out += fmt::format(" {:>9}", fmt::format("{:g}%", 100.0 * report.reference_noise));
  out += '\n';
  for (std::size_t row = 0; row < reports.front().rows.size(); ++row) {
    out += fmt::format("{:<28}", reports.front().rows[row].method);
    for (const EvaluationReport& report : reports) out += fmt::format(" {:>9.3f}", report.rows[row].pmd * 1e4);
    out += '\n';
  }
  return out;
}

std::string format_report(const EvaluationReport& report) {
  const bool self_pairs = std::any_of(report.rows.begin(), report.rows.end(), [](const MethodScores& row) { return row.self_rms_mm_per_m >= 0; });
  std::string out = fmt::format("{} pairs, {} protocol; PMD (mean, median), EL, CD x1e-4 m^2; torn % of edges; MaxDist x1e-1 m; joints mm; weights L1; time per pair{}\n",
                                report.pairs, report.protocol, self_pairs ? "; self pairs mm per m of size" : "");
  out += fmt::format("{:<28} {:>9} {:>9} {:>9} {:>9} {:>7} {:>8} {:>8} {:>7} {:>9}{}\n", "method", "PMD", "median", "EL", "CD", "torn", "MaxDist", "joints", "W L1",
                     "ms/pair", self_pairs ? fmt::format(" {:>9}", "self") : "");
  for (const MethodScores& row : report.rows) {
    const std::string joints = row.joint_error_mm < 0 ? "-" : fmt::format("{:.1f}", row.joint_error_mm);
    const std::string weights = row.weight_l1 < 0 ? "-" : fmt::format("{:.3f}", row.weight_l1);
    out += fmt::format("{:<28} {:>9.3f} {:>9.3f} {:>9.3f} {:>9.3f} {:>7.2f} {:>8.3f} {:>8} {:>7} {:>9.1f}", row.method, row.pmd * 1e4,
                       row.median_pmd * 1e4, row.edge_length * 1e4, row.chamfer * 1e4, 100.0 * row.torn, row.max_distance * 10, joints, weights,
                       row.seconds_per_pair * 1e3);
    if (self_pairs) out += row.self_rms_mm_per_m < 0 ? fmt::format(" {:>9}", "-") : fmt::format(" {:>9.2f}", row.self_rms_mm_per_m);
    out += '\n';
  }
  const MethodScores* identity = identity_row(report);
  if (identity == nullptr || report.rows.front().pair_pmd.empty()) return out;
  out += fmt::format("pairs against identity, % of {}: {:>9} {:>9} {:>9}\n", report.pairs, "<=id/10", "<=id/3", "worse");
  for (const MethodScores& row : report.rows) {
    if (&row == identity) continue;
    const PairOutcomes o = pair_outcomes(row.pair_pmd, identity->pair_pmd);
    out += fmt::format("{:<28} {:>9.1f} {:>9.1f} {:>9.1f}\n", row.method, percent(o.within_tenth, o.pairs), percent(o.within_third, o.pairs), percent(o.worse, o.pairs));
  }
  const MethodScores& first = report.rows.front();
  out += fmt::format("worst pairs of {} (PMD / identity's):", first.method);
  for (const std::size_t i : worst_pairs(first.pair_pmd, identity->pair_pmd, kWorstPairs)) {
    const std::string name = i < report.pair_names.size() ? report.pair_names[i] : fmt::format("#{}", i);
    out += fmt::format(" {} {:.2f};", name, identity->pair_pmd[i] > 0 ? first.pair_pmd[i] / identity->pair_pmd[i] : 0.0);
  }
  out += '\n';
  return out;
}

nlohmann::json report_json(const EvaluationReport& report) {
  nlohmann::json rows = nlohmann::json::array();
  for (const MethodScores& row : report.rows) {
    nlohmann::json item = {{"method", row.method}, {"pmd_1e4", row.pmd * 1e4}, {"median_pmd_1e4", row.median_pmd * 1e4}, {"torn_percent", 100.0 * row.torn},
                           {"el_1e4", row.edge_length * 1e4}, {"cd_1e4", row.chamfer * 1e4},
                           {"max_dist_1e1", row.max_distance * 10}, {"seconds_per_pair", row.seconds_per_pair}};
    if (row.joint_error_mm >= 0) item["joint_error_mm"] = row.joint_error_mm;
    if (row.weight_l1 >= 0) item["weight_l1"] = row.weight_l1;
    if (row.self_rms_mm_per_m >= 0) item["self_rms_mm_per_m"] = row.self_rms_mm_per_m;
    nlohmann::json per_pair = nlohmann::json::array();
    for (const double pmd : row.pair_pmd) per_pair.push_back(pmd * 1e4);
    item["pair_pmd_1e4"] = per_pair;
    nlohmann::json per_pair_torn = nlohmann::json::array();
    for (const double torn : row.pair_torn) per_pair_torn.push_back(100.0 * torn);
    item["pair_torn_percent"] = per_pair_torn;
    if (const MethodScores* identity = identity_row(report); identity != nullptr && identity != &row) {
      const PairOutcomes o = pair_outcomes(row.pair_pmd, identity->pair_pmd);
      item["pairs_within_tenth_of_identity_percent"] = percent(o.within_tenth, o.pairs);
      item["pairs_within_third_of_identity_percent"] = percent(o.within_third, o.pairs);
      item["pairs_worse_than_identity_percent"] = percent(o.worse, o.pairs);
    }
    rows.push_back(item);
  }
  nlohmann::json json = {{"format", "skinpose-eval"}, {"version", 1}, {"protocol", report.protocol}, {"pairs", report.pairs},
                         {"reference_noise", report.reference_noise}, {"rows", rows}, {"pair_names", report.pair_names}};
  if (const MethodScores* identity = identity_row(report); identity != nullptr && !report.rows.empty()) {
    nlohmann::json worst = nlohmann::json::array();
    for (const std::size_t i : worst_pairs(report.rows.front().pair_pmd, identity->pair_pmd, kWorstPairs)) {
      worst.push_back({{"pair", i < report.pair_names.size() ? report.pair_names[i] : std::to_string(i)},
                       {"pmd_1e4", report.rows.front().pair_pmd[i] * 1e4},
                       {"identity_pmd_1e4", identity->pair_pmd[i] * 1e4}});
    }
    json["worst_pairs"] = worst;
  }
  return json;
}

}  // namespace skinpose
