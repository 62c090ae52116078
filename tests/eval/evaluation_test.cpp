#include "skinpose/eval/evaluation.h"

#include <cmath>

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "skinpose/body/smpl_body.h"
#include "skinpose/data/pair_dataset.h"
#include "skinpose/eval/metrics.h"
#include "skinpose/io/mesh_io.h"
#include "skinpose/nn/skinpose_model.h"
#include "skinpose/util/error.h"
#include "support/synthetic_smpl.h"
#include "support/test_meshes.h"
#include "support/tiny_network.h"

namespace skinpose {
namespace {

struct TinySet {
  test::ScratchDir dir;
  std::filesystem::path model = dir.path("tiny.pt");

  TinySet() {
    const PairGenerator generator(std::make_shared<SmplBody>(test::write_synthetic_smpl(dir.path("smpl.npz"))));
    PairDatasetOptions options;
    options.pairs = 3;
    options.seed = 4;
    options.show_progress = false;
    write_pair_dataset(dir.path("pairs"), generator, options);
    torch::manual_seed(1);
    NetworkConfig config = test::tiny_network();
    config.network_vertices = test::kSyntheticSmplVertices;
    SkinposeModel network(config);
    save_model(model, network);
  }

  /// The tiny model on the three pairs, quietly.
  EvaluationOptions options() const {
    EvaluationOptions out;
    out.pairs = dir.path("pairs");
    out.models = {model};
    out.show_progress = false;
    return out;
  }
};

TEST(Evaluation, EveryRowIsFiniteAndIdentityIsTheDirectPmd) {
  const TinySet set;
  EvaluationOptions options = set.options();
  const EvaluationReport report = evaluate(options);
  ASSERT_EQ(report.pairs, 3);
  ASSERT_EQ(report.rows.size(), 4u);
  EXPECT_EQ(report.rows[0].method, "tiny.pt");
  EXPECT_EQ(report.rows[1].method, "N(D) skeleton LBS");
  EXPECT_EQ(report.rows[2].method, "oracle rig + N(D)");
  EXPECT_EQ(report.rows[3].method, "identity");
  for (const MethodScores& row : report.rows) {
    for (const double value : {row.pmd, row.edge_length, row.chamfer, row.max_distance}) EXPECT_TRUE(std::isfinite(value)) << row.method;
  }
  EXPECT_GE(report.rows[0].joint_error_mm, 0);
  EXPECT_GE(report.rows[0].weight_l1, 0);
  EXPECT_LT(report.rows[2].joint_error_mm, 0);  // the oracle has no predicted rig

  double identity = 0;
  for (const PairFiles& pair : read_pair_manifest(options.pairs)) {
    identity += point_mean_squared_distance(read_mesh(pair.source).vertices, read_mesh(pair.target).vertices);
  }
  EXPECT_NEAR(report.rows[3].pmd, identity / 3, 1e-12);
  // The true skeletons pose the source far better than leaving it alone.
  EXPECT_LT(report.rows[2].pmd, 0.5 * report.rows[3].pmd);

  const nlohmann::json json = report_json(report);
  EXPECT_EQ(json["rows"].size(), 4u);
  EXPECT_NE(format_report(report).find("oracle rig + N(D)"), std::string::npos);
}

TEST(Evaluation, PairOutcomesCountEachPairAgainstIdentity) {
  const std::vector<double> identity = {10, 10, 10, 10, 3, 0};
  const std::vector<double> method = {1, 3.4, 3, 11, 0.1, 0};  // ≤/10, neither, ≤/3, worse, ≤/10, a self pair
  const PairOutcomes outcomes = pair_outcomes(method, identity);
  EXPECT_EQ(outcomes.pairs, 6);
  EXPECT_EQ(outcomes.within_tenth, 3);  // 1 ≤ 1, 0.1 ≤ 0.3 and 0 ≤ 0
  EXPECT_EQ(outcomes.within_third, 4);
  EXPECT_EQ(outcomes.worse, 1);
  const std::vector<std::size_t> worst = worst_pairs(method, identity, 3);
  EXPECT_EQ(worst, (std::vector<std::size_t>{3, 1, 2}));
  EXPECT_EQ(worst_pairs({0.0, 1.0}, {0.0, 0.0}, 5), (std::vector<std::size_t>{1, 0}));  // a moved self pair is the worst
  EXPECT_THROW((void)pair_outcomes({1.0}, {1.0, 2.0}), InvalidInputError);
}

TEST(Evaluation, TheReportNamesItsWorstPairsAndKeepsResultsWhenAsked) {
  const TinySet set;
  EvaluationOptions options = set.options();
  options.keep_results = true;
  const EvaluationReport report = evaluate(options);
  ASSERT_EQ(report.pair_names.size(), 3u);
  ASSERT_EQ(report.results.size(), 3u);
  EXPECT_EQ(report.results[0].rows(), read_mesh(read_pair_manifest(options.pairs)[0].source).vertex_count());
  const std::string table = format_report(report);
  EXPECT_NE(table.find("pairs against identity"), std::string::npos);
  EXPECT_NE(table.find("worst pairs of tiny.pt"), std::string::npos);
  const std::size_t worst = worst_pairs(report.rows[0].pair_pmd, report.rows[3].pair_pmd, 1).front();
  EXPECT_NE(table.find(report.pair_names[worst]), std::string::npos);
  const nlohmann::json json = report_json(report);
  EXPECT_EQ(json["worst_pairs"].size(), 3u);
  EXPECT_EQ(json["worst_pairs"][0]["pair"], report.pair_names[worst]);
  const PairOutcomes outcomes = pair_outcomes(report.rows[2].pair_pmd, report.rows[3].pair_pmd);
  EXPECT_DOUBLE_EQ(json["rows"][2]["pairs_worse_than_identity_percent"].get<double>(), 100.0 * outcomes.worse / 3);
  EXPECT_FALSE(json["rows"][3].contains("pairs_worse_than_identity_percent"));
}

TEST(Evaluation, SelfPairsSayHowFarASourcePosedLikeItselfMoves) {
  const TinySet set;
  EvaluationOptions options = set.options();
  EXPECT_LT(evaluate(options).rows[0].self_rms_mm_per_m, 0);  // not measured unless asked
  EXPECT_EQ(format_report(evaluate(options)).find("self"), std::string::npos);
  options.self_pairs = true;
  const EvaluationReport report = evaluate(options);
  // Even an untrained model gives a source back (the fit's start from rest).
  EXPECT_GE(report.rows[0].self_rms_mm_per_m, 0);
  EXPECT_LT(report.rows[0].self_rms_mm_per_m, 1.0);
  for (std::size_t row = 1; row < report.rows.size(); ++row) EXPECT_LT(report.rows[row].self_rms_mm_per_m, 0) << report.rows[row].method;
  EXPECT_NE(format_report(report).find("self"), std::string::npos);
  EXPECT_TRUE(report_json(report)["rows"][0].contains("self_rms_mm_per_m"));
}

TEST(Evaluation, NoiseSweepNoisesTheReferenceByAFractionOfItsHeight) {
  const TinySet set;
  EvaluationOptions options = set.options();
  const std::vector<EvaluationReport> sweep = evaluate_noise(options, {0.0, 0.01});
  ASSERT_EQ(sweep.size(), 2u);
  const EvaluationReport clean = evaluate(options);
  EXPECT_EQ(sweep[0].rows[0].pmd, clean.rows[0].pmd);  // σ = 0 is the plain evaluation
  // At 1 %: the reference the methods met is the file's plus noise of RMS 1 % of its height.
  const Mesh reference = read_mesh(read_pair_manifest(options.pairs).front().reference);
  const float height = reference.vertices.col(1).maxCoeff() - reference.vertices.col(1).minCoeff();
  const double rms = std::sqrt((sweep[1].first_reference.vertices - reference.vertices).squaredNorm() / static_cast<double>(reference.vertices.size()));
  EXPECT_NEAR(rms, 0.01 * height, 0.0015 * height);
  EXPECT_EQ(sweep[1].first_result.vertex_count(), read_mesh(read_pair_manifest(options.pairs).front().source).vertex_count());
  // The reference's noise leaves identity and the oracle (true rigs) alone; on the source too, it does not.
  EXPECT_EQ(sweep[1].rows[3].pmd, clean.rows[3].pmd);
  EXPECT_EQ(sweep[1].rows[2].pmd, clean.rows[2].pmd);
  EXPECT_NE(sweep[1].rows[0].pmd, clean.rows[0].pmd);
  options.noise_on_source = true;
  EXPECT_GT(evaluate_noise(options, {0.01})[0].rows[3].pmd, clean.rows[3].pmd);
  const std::string table = format_noise_table(sweep);
  EXPECT_NE(table.find("1%"), std::string::npos);
  EXPECT_NE(table.find("N(D) skeleton LBS"), std::string::npos);
  EXPECT_THROW(evaluate_noise(options, {-0.1}), InvalidInputError);
}

TEST(Evaluation, MissingPairsOrModelAreErrors) {
  const TinySet set;
  EvaluationOptions options;
  options.pairs = set.dir.path("nowhere");
  options.models = {set.model};
  EXPECT_THROW(evaluate(options), IoError);
  options.pairs = set.dir.path("pairs");
  options.models = {set.dir.path("missing.pt")};
  EXPECT_THROW(evaluate(options), IoError);
}

TEST(Evaluation, PairsOfAnotherSkeletonThanTheModelsAreRefused) {
  const TinySet set;
  NetworkConfig config = test::tiny_network();
  config.network_vertices = test::kSyntheticSmplVertices;
  config.skeleton = Skeleton("tripod", {"hub", "left_leg", "right_leg", "tail"}, {-1, 0, 0, 0});
  SkinposeModel network(config);
  save_model(set.dir.path("tripod.pt"), network);
  EvaluationOptions options;
  options.pairs = set.dir.path("pairs");
  options.models = {set.dir.path("tripod.pt")};
  options.show_progress = false;
  try {
    evaluate(options);
    FAIL() << "accepted";
  } catch (const InvalidInputError& error) {
    EXPECT_NE(std::string(error.what()).find("not the tripod (4 joints) skeleton"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace skinpose
