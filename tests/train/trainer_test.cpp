#include "skinpose/train/trainer.h"

#include <algorithm>
#include <array>
#include <fstream>
#include <numbers>

#include <torch/optim/adam.h>
#include <torch/torch.h>

#include <gtest/gtest.h>

#include "skinpose/body/smpl_body.h"
#include "skinpose/nn/skinpose_model.h"
#include "skinpose/train/cosine_schedule.h"
#include "skinpose/train/losses.h"
#include "skinpose/train/training_batch.h"
#include "skinpose/train/training_step.h"
#include "skinpose/util/error.h"
#include "support/synthetic_smpl.h"
#include "support/test_meshes.h"
#include "training_log.h"
#include "support/tiny_network.h"

namespace skinpose {
namespace {

TEST(Losses, MatchHandComputation) {
  const torch::Tensor predicted = torch::tensor({{{0.5f, 0.5f, 0.0f}}});
  const torch::Tensor truth = torch::tensor({{{1.0f, 0.0f, 0.0f}}});
  // top-2 of the prediction: joints 0 and 1; KL term = −(1·log(0.5/1)) / (n·m) = log 2 / 3.
  EXPECT_NEAR(skinning_weight_loss(predicted, truth, 2).item<float>(), std::log(2.0f) / 3.0f, 1e-6f);
  EXPECT_NEAR(skinning_weight_loss(predicted, truth, 2, /*cross_entropy=*/true).item<float>(), std::log(2.0f) / 3.0f, 1e-6f);
  EXPECT_NEAR(skinning_weight_loss(truth, truth, 2).item<float>(), 0.0f, 1e-6f);
  const torch::Tensor a = torch::tensor({{{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}}});
  const torch::Tensor b = torch::tensor({{{0.0f, 0.0f, 0.0f}, {3.0f, 0.0f, 0.0f}}});
  EXPECT_FLOAT_EQ(vertex_loss(a, b).item<float>(), 2.0f);  // (0 + 4) / 2
  EXPECT_FLOAT_EQ(joint_loss(a, b).item<float>(), 2.0f);
  const torch::Tensor edges = torch::tensor({{{0, 1}}}, torch::kLong);
  EXPECT_FLOAT_EQ(edge_length_loss(a, b, edges).item<float>(), 4.0f);  // (1 − 3)²
}

TEST(CosineSchedule, AnnealsFromStartToMinimum) {
  const CosineSchedule schedule(1e-3, 100, 1e-5);
  EXPECT_DOUBLE_EQ(schedule.rate(0), 1e-3);
  EXPECT_NEAR(schedule.rate(50), 0.5 * (1e-3 + 1e-5), 1e-12);
  EXPECT_DOUBLE_EQ(schedule.rate(100), 1e-5);
  EXPECT_DOUBLE_EQ(schedule.rate(500), 1e-5);
}

TEST(CosineSchedule, WarmsUpLinearlyThenAnneals) {
  const CosineSchedule schedule(1e-3, 100, 0.0, /*warmup_steps=*/10);
  EXPECT_DOUBLE_EQ(schedule.rate(0), 1e-4);
  EXPECT_DOUBLE_EQ(schedule.rate(4), 5e-4);
  EXPECT_DOUBLE_EQ(schedule.rate(9), 1e-3);
  EXPECT_NEAR(schedule.rate(50), 0.5e-3, 1e-12);  // the cosine keeps its own clock
  EXPECT_LT(schedule.rate(10), 1e-3);
}

class SyntheticTraining : public ::testing::Test {
 protected:
  test::ScratchDir dir;
  std::shared_ptr<const PairGenerator> generator =
      std::make_shared<const PairGenerator>(std::make_shared<SmplBody>(test::write_synthetic_smpl(dir.path("smpl.npz"))));
};

TEST_F(SyntheticTraining, BoxFiguresAreDrawnForTheirShareOfTheBatches) {
  // Generators told apart by identity: which one a batch draws is all that is tested.
  const std::shared_ptr<const BodyModel> body = std::make_shared<SmplBody>(dir.path("smpl.npz"));
  TrainingData data;
  for (int g = 0; g < 3; ++g) data.generators.push_back(std::make_shared<const PairGenerator>(body));
  std::vector<const PairGenerator*> plain_picks;
  for (long long step = 0; step < 4000; ++step) plain_picks.push_back(&batch_generator(data, 7, step));
  for (int g = 0; g < 2; ++g) data.box_generators.push_back(std::make_shared<const PairGenerator>(body));
  data.box_share = 0.25;
  int box = 0, unchanged = 0;
  std::array<int, 2> per_box{};
  for (long long step = 0; step < 4000; ++step) {
    const PairGenerator* picked = &batch_generator(data, 7, step);
    for (int g = 0; g < 2; ++g) {
      if (picked == data.box_generators[static_cast<std::size_t>(g)].get()) ++per_box[static_cast<std::size_t>(g)];
    }
    if (picked == data.box_generators[0].get() || picked == data.box_generators[1].get()) {
      ++box;
    } else {
      unchanged += picked == plain_picks[static_cast<std::size_t>(step)] ? 1 : 0;
    }
  }
  EXPECT_NEAR(box / 4000.0, 0.25, 0.03);
  EXPECT_GT(std::min(per_box[0], per_box[1]), 350);  // both layouts drawn
  EXPECT_EQ(unchanged, 4000 - box);                  // the other batches keep the picks they had
  data.box_share = 0.0;
  for (long long step = 0; step < 200; ++step) EXPECT_NE(&batch_generator(data, 7, step), data.box_generators[0].get());
}

TEST_F(SyntheticTraining, LowPolyBodiesAreDrawnForTheirShareBesideBoxFigures) {
  const std::shared_ptr<const BodyModel> body = std::make_shared<SmplBody>(dir.path("smpl.npz"));
  TrainingData data;
  data.generators.push_back(std::make_shared<const PairGenerator>(body));
  data.box_generators.push_back(std::make_shared<const PairGenerator>(body));
  data.box_share = 0.2;
  std::vector<const PairGenerator*> box_picks;
  for (long long step = 0; step < 4000; ++step) box_picks.push_back(&batch_generator(data, 5, step));
  for (int g = 0; g < 3; ++g) data.low_poly_generators.push_back(std::make_shared<const PairGenerator>(body));
  data.low_poly_share = 0.3;
  int boxes = 0, low_poly = 0, boxes_kept = 0;
  for (long long step = 0; step < 4000; ++step) {
    const PairGenerator* picked = &batch_generator(data, 5, step);
    const bool box = picked == data.box_generators[0].get();
    boxes += box ? 1 : 0;
    boxes_kept += box && box_picks[static_cast<std::size_t>(step)] == picked ? 1 : 0;
    for (const auto& generator : data.low_poly_generators) low_poly += picked == generator.get() ? 1 : 0;
  }
  EXPECT_NEAR(boxes / 4000.0, 0.2, 0.03);
  EXPECT_NEAR(low_poly / 4000.0, 0.3, 0.03);
  EXPECT_EQ(boxes_kept, boxes);  // the box figures keep their batches
  // Artists' characters take their share after both, which keep their batches.
  std::vector<const PairGenerator*> before;
  for (long long step = 0; step < 4000; ++step) before.push_back(&batch_generator(data, 5, step));
  for (int g = 0; g < 2; ++g) data.artist_generators.push_back(std::make_shared<const PairGenerator>(body));
  data.artist_share = 0.25;
  int artists = 0, others_kept = 0;
  for (long long step = 0; step < 4000; ++step) {
    const PairGenerator* picked = &batch_generator(data, 5, step);
    const bool artist = picked == data.artist_generators[0].get() || picked == data.artist_generators[1].get();
    artists += artist ? 1 : 0;
    const PairGenerator* was = before[static_cast<std::size_t>(step)];
    const bool was_other = was == data.box_generators[0].get() ||
                           std::any_of(data.low_poly_generators.begin(), data.low_poly_generators.end(), [&](const auto& g) { return g.get() == was; });
    others_kept += was_other && picked == was ? 1 : 0;
    if (was_other) EXPECT_EQ(picked, was);
  }
  EXPECT_NEAR(artists / 4000.0, 0.25, 0.03);
  EXPECT_GT(others_kept, 0);
}

TEST_F(SyntheticTraining, TransferOverfitsTwoPairs) {
  torch::manual_seed(0);
  at::set_num_threads(2);
  SkinposeModel model(test::tiny_network());
  const TrainingBatch batch = make_training_batch(generator->generate_batch(4, 0, 2, 1), 24, test::tiny_network().knn);
  torch::optim::Adam optimizer(model->transfer->parameters(), torch::optim::AdamOptions(2e-3));
  double first = 0, last = 0;
  for (int step = 0; step < 300; ++step) {
    optimizer.zero_grad();
    const torch::Tensor loss = vertex_loss(model->transfer->forward(batch.input), batch.target);  // ground-truth rigs in
    loss.backward();
    optimizer.step();
    if (step == 0) first = loss.item<double>();
    last = loss.item<double>();
  }
  EXPECT_LT(last, first / 10.0) << "first " << first << " last " << last;
}

TEST_F(SyntheticTraining, GroundTruthTopKPutsTheRigsWeightsOnTheTrueSupport) {
  torch::manual_seed(2);
  SkinposeModel model(test::tiny_network());
  const TrainingBatch batch = make_training_batch(generator->generate_batch(4, 0, 2, 1), 24, test::tiny_network().knn);
  const RigPrediction rig = model->rigging->forward(batch.input.source_vertices, batch.input.source_rings, batch.input.source_knn, batch.source_weights);
  const torch::Tensor true_top = std::get<1>(batch.source_weights.topk(test::tiny_network().sparse_top_k, -1));
  const torch::Tensor on_true_top = torch::zeros_like(rig.weights).scatter(-1, true_top, 1.0) > 0;
  EXPECT_FALSE(((rig.weights > 0) & ~on_true_top).any().item<bool>());
  // The stage's weight loss sees those weights: eq. (17) sums over the true joints, which an
  // untrained rig's own top k mostly misses.
  StageSettings stage = stage_settings(1);
  const double own = stage_losses(model, batch, stage).weights.item<double>();
  stage.ground_truth_top_k = true;
  const double given = stage_losses(model, batch, stage).weights.item<double>();
  EXPECT_NE(given, own);
}

TEST_F(SyntheticTraining, ResumeReproducesTheUninterruptedLossCurve) {
  at::set_num_threads(1);
  TrainOptions options;
  options.stages = {1, 3};
  options.steps = {4, 4};
  options.batch = 2;
  options.validation_pairs = 2;
  options.validate_every = 100;
  options.log_every = 1;
  options.show_progress = false;
  options.network = test::tiny_network();
  torch::manual_seed(5);
  options.out = dir.path("straight.pt");
  train(options, {{generator}, generator, nullptr, {}, 0.0});
  const std::vector<double> straight = test::logged_losses(dir.path("straight.pt.log.jsonl"));
  ASSERT_EQ(straight.size(), 8u);

  torch::manual_seed(5);
  options.out = dir.path("resumed.pt");
  options.stop_after = 6;  // stops inside stage 3, after its second step
  train(options, {{generator}, generator, nullptr, {}, 0.0});
  options.stop_after = -1;
  options.resume = true;
  torch::manual_seed(99);  // resuming must not depend on the initial weights
  train(options, {{generator}, generator, nullptr, {}, 0.0});
  const std::vector<double> resumed = test::logged_losses(dir.path("resumed.pt.log.jsonl"));
  ASSERT_EQ(resumed.size(), 8u);
  for (std::size_t i = 0; i < straight.size(); ++i) EXPECT_DOUBLE_EQ(resumed[i], straight[i]) << "step " << i;
  EXPECT_TRUE(std::filesystem::exists(dir.path("resumed.pt")));
  EXPECT_TRUE(std::filesystem::exists(dir.path("resumed.pt.best")));
  EXPECT_NO_THROW(load_model(dir.path("resumed.pt")));
}

TEST_F(SyntheticTraining, InitRiggingCopiesTheRigIntoANetworkWithAnotherTransferPrior) {
  at::set_num_threads(1);
  torch::manual_seed(8);
  SkinposeModel rigged(test::tiny_network());
  save_model(dir.path("rig.pt"), rigged);
  TrainOptions options;
  options.stages = {2};  // the rig is frozen in stage 2: it must come out as it went in
  options.steps = {2};
  options.batch = 1;
  options.validation_pairs = 1;
  options.show_progress = false;
  options.network = test::tiny_network();
  options.network.transfer_prior = "skeleton_lbs";
  options.init_rigging = dir.path("rig.pt");
  options.out = dir.path("prior.pt");
  train(options, {{generator}, generator, nullptr, {}, 0.0});
  const LoadedModel trained = load_model(dir.path("prior.pt"));
  EXPECT_EQ(trained.model->config().transfer_prior, "skeleton_lbs");
  auto expected = rigged->rigging->named_parameters();
  for (const auto& item : trained.model->rigging->named_parameters()) EXPECT_TRUE(torch::equal(item.value(), *expected.find(item.key()))) << item.key();

  options.network.rig_head_width = 7;  // another rigging shape is refused, naming the file
  options.out = dir.path("bad.pt");
  EXPECT_THROW(train(options, {{generator}, generator, nullptr, {}, 0.0}), InvalidInputError);
}

TEST_F(SyntheticTraining, InitGoesOnAtAnotherNetworkResolutionButNotAnotherShape) {
  at::set_num_threads(1);
  torch::manual_seed(9);
  NetworkConfig coarse = test::tiny_network();
  coarse.network_vertices = 100;
  SkinposeModel initial(coarse);
  save_model(dir.path("coarse.pt"), initial);
  TrainOptions options;
  options.stages = {2};  // the rig is frozen: it comes out as it went in
  options.steps = {1};
  options.batch = 1;
  options.validation_pairs = 1;
  options.show_progress = false;
  options.network = test::tiny_network();
  options.network.network_vertices = 144;
  options.init = dir.path("coarse.pt");
  options.out = dir.path("fine.pt");
  train(options, {{generator}, generator, nullptr, {}, 0.0});
  const LoadedModel trained = load_model(dir.path("fine.pt"));
  EXPECT_EQ(trained.model->config().network_vertices, 144);
  auto expected = initial->rigging->named_parameters();
  for (const auto& item : trained.model->rigging->named_parameters()) EXPECT_TRUE(torch::equal(item.value(), *expected.find(item.key()))) << item.key();
  options.network.decoder_width = 32;
  options.out = dir.path("other.pt");
  EXPECT_THROW(train(options, {{generator}, generator, nullptr, {}, 0.0}), InvalidInputError);
}

}  // namespace
}  // namespace skinpose
