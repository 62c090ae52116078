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
};

TEST(Evaluation, EveryRowIsFiniteAndIdentityIsTheDirectPmd) {
  const TinySet set;
  EvaluationOptions options;
  options.pairs = set.dir.path("pairs");
  options.models = {set.model};
  options.show_progress = false;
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

}  // namespace
}  // namespace skinpose
