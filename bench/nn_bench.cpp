// Speed of the networks at the network resolution on this machine's cores: forward and
// forward+backward per sample, next to the textbook EdgeConv formulation (per-edge MLP).
#include <benchmark/benchmark.h>

#include <ATen/Parallel.h>
#include <torch/torch.h>

#include "skinpose/nn/gk_edge_conv.h"
#include "skinpose/nn/knn.h"
#include "skinpose/nn/mesh_topology.h"
#include "skinpose/nn/skinpose_model.h"
#include "skinpose/util/allocator.h"
#include "skinpose/runtime/threads.h"
#include "skinpose/train/training_step.h"
#include "skinpose/mesh/simplify.h"
#include "support/test_meshes.h"

#include <map>

namespace skinpose {
namespace {

constexpr int kBatch = 4;

/// A sphere simplified to `vertices` (the network resolution is the second benchmark
/// argument), its rings, batched.
struct Inputs {
  torch::Tensor vertices, rings, edges;
  explicit Inputs(int count) {
    torch::manual_seed(0);
    const Mesh mesh = simplify_to_vertex_count(test::icosphere(5), count).mesh;
    vertices = vertex_tensor(mesh.vertices).unsqueeze(0).repeat({kBatch, 1, 1}) * 0.8;
    rings = ring_neighbors(mesh.vertices, mesh.triangles).unsqueeze(0).repeat({kBatch, 1, 1});
    edges = edge_tensor(mesh.triangles).unsqueeze(0).repeat({kBatch, 1, 1});
  }
};

const Inputs* current = nullptr;
const Inputs& inputs() { return *current; }

void set_threads(benchmark::State& state) {
  static std::map<int, Inputs> made;
  static const bool configured = (keep_freed_memory_for_reuse(), true);  // as the command line does
  (void)configured;
  set_thread_count(static_cast<int>(state.range(0)));  // as the command line does
  const int count = state.range(1) > 0 ? static_cast<int>(state.range(1)) : 2000;
  current = &made.try_emplace(count, count).first->second;
  state.counters["vertices"] = static_cast<double>(current->vertices.size(1));
}

void gk_layer(benchmark::State& state, bool reference, bool backward) {
  set_threads(state);
  GKEdgeConv layer(64, 64, 16);
  const torch::Tensor x = torch::randn({kBatch, inputs().vertices.size(1), 64}, torch::requires_grad(backward));
  for (auto _ : state) {
    torch::Tensor y = reference ? layer->forward_reference(x, inputs().rings) : layer->forward(x, inputs().rings);
    if (backward) y.sum().backward();
    benchmark::DoNotOptimize(y.data_ptr());
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
}
void BM_GKEdgeConv64_Forward(benchmark::State& s) { gk_layer(s, false, false); }
void BM_GKEdgeConv64_Forward_Reference(benchmark::State& s) { gk_layer(s, true, false); }
void BM_GKEdgeConv64_Backward(benchmark::State& s) { gk_layer(s, false, true); }
void BM_GKEdgeConv64_Backward_Reference(benchmark::State& s) { gk_layer(s, true, true); }
BENCHMARK(BM_GKEdgeConv64_Forward)->Args({2, 2000})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GKEdgeConv64_Forward_Reference)->Args({2, 2000})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GKEdgeConv64_Backward)->Args({2, 2000})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GKEdgeConv64_Backward_Reference)->Args({2, 2000})->Unit(benchmark::kMillisecond);

/// The dynamic kNN of one layer (64 channels), our selection against a whole-matrix at::topk.
void knn(benchmark::State& state, bool reference) {
  set_threads(state);
  const torch::Tensor x = torch::randn({kBatch, inputs().vertices.size(1), 64});
  for (auto _ : state) benchmark::DoNotOptimize((reference ? knn_indices_reference(x, 16) : knn_indices(x, 16)).data_ptr());
  state.SetItemsProcessed(state.iterations() * kBatch);
}
void BM_Knn64(benchmark::State& s) { knn(s, false); }
void BM_Knn64_Reference(benchmark::State& s) { knn(s, true); }
BENCHMARK(BM_Knn64)->Args({2, 1000})->Args({2, 2000})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Knn64_Reference)->Args({2, 1000})->Args({2, 2000})->Unit(benchmark::kMillisecond);

/// Multiply-add FLOPs (×2) of one GKEdgeConv layer's dense parts on V points: the kNN
/// distance matmul, two EdgeConv projections each, and the mixing layer.
double gk_flops(double v, double in, double out) { return 2.0 * (v * v * in + 4.0 * v * in * out + v * 2.0 * out * out); }

/// Forward FLOPs per sample of the rigging or transfer network at V vertices (the gathers,
/// maxes and top-k are memory-bound and not counted).
double network_flops(const NetworkConfig& c, double v, bool transfer) {
  double flops = 0.0;
  const double joints = c.joint_count();
  const auto encoder = [&](const std::vector<int>& widths) {
    double in = 3.0, total = 0.0, sum = 0.0;
    for (const int w : widths) total += gk_flops(v, in, w), in = w, sum += w;
    return std::make_pair(total, sum);
  };
  if (!transfer) {
    const auto [weights, local] = encoder(c.rig_widths);
    const auto [joint_encoder, features] = encoder(c.rig_widths);
    flops += weights + joint_encoder;
    flops += 2.0 * v * (local * c.rig_global_width + (local + c.rig_global_width) * c.rig_head_width + c.rig_head_width * c.rig_head_width +
                        c.rig_head_width * joints);
    flops += 2.0 * v * joints * (features + 3.0);  // pooling
  } else {
    const auto [encoder_flops, features] = encoder(c.transfer_widths);
    flops += 2.0 * encoder_flops + 2.0 * 2.0 * v * joints * features;  // source and reference, pooling
    flops += 2.0 * v * joints * c.latent_transform_width();            // unpooling
    flops += 2.0 * v * ((c.latent_transform_width() + 3.0) * c.decoder_width + c.decoder_width * c.decoder_width / 2.0 + c.decoder_width / 2.0 * 3.0);
  }
  return flops;
}

void full_model(benchmark::State& state, bool transfer, bool backward) {
  set_threads(state);
  SkinposeModel model(NetworkConfig::standard());
  const torch::Tensor weights = torch::softmax(torch::randn({kBatch, inputs().vertices.size(1), 24}), -1);
  const torch::Tensor joints = torch::randn({kBatch, 24, 3}) * 0.3;
  for (auto _ : state) {
    torch::Tensor loss;
    if (transfer) {
      const TransferInput in{inputs().vertices, inputs().rings, weights, joints, inputs().vertices, inputs().rings, weights, joints, torch::Tensor(), torch::Tensor()};  // kNN built inside
      loss = model->transfer->forward(in).pow(2).mean();
    } else {
      const RigPrediction rig = model->rigging->forward(inputs().vertices, inputs().rings);
      loss = rig.weights.pow(2).mean() + rig.joints.pow(2).mean();
    }
    if (backward) loss.backward();
    benchmark::DoNotOptimize(loss.data_ptr());
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
  const double flops = network_flops(model->config(), static_cast<double>(inputs().vertices.size(1)), transfer) * (backward ? 3.0 : 1.0);
  state.counters["GFLOP_per_sample"] = flops / 1e9;
  state.counters["GFLOPs"] = benchmark::Counter(flops * kBatch * static_cast<double>(state.iterations()) / 1e9, benchmark::Counter::kIsRate);
}
void BM_RiggingNet_Forward(benchmark::State& s) { const torch::NoGradGuard g; full_model(s, false, false); }
void BM_RiggingNet_ForwardBackward(benchmark::State& s) { full_model(s, false, true); }
void BM_TransferNet_Forward(benchmark::State& s) { const torch::NoGradGuard g; full_model(s, true, false); }
void BM_TransferNet_ForwardBackward(benchmark::State& s) { full_model(s, true, true); }
BENCHMARK(BM_RiggingNet_Forward)->Args({2, 1000})->Args({2, 2000})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RiggingNet_ForwardBackward)->Args({2, 1000})->Args({2, 1500})->Args({2, 2000})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TransferNet_Forward)->Args({2, 1000})->Args({2, 2000})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TransferNet_ForwardBackward)->Args({2, 1000})->Args({2, 1500})->Args({2, 2000})->Unit(benchmark::kMillisecond);

/// One whole training step of stage 1, 2 or 3 (the first argument) on a prepared batch, as
/// the trainer runs it: rig source and reference, transfer, eq. (15), backward, clip, Adam.
/// (The trainer prepares batches, kNN of the positions included, on a background thread.)
void BM_TrainingStep(benchmark::State& state) {
  set_threads(state);
  SkinposeModel model(NetworkConfig::standard());
  const StageSettings stage = stage_settings(static_cast<int>(state.range(2)));
  TrainingBatch batch;
  batch.source_weights = batch.reference_weights = torch::softmax(4.0 * torch::randn({kBatch, inputs().vertices.size(1), 24}), -1);
  batch.source_joints = batch.reference_joints = torch::randn({kBatch, 24, 3}) * 0.3;
  const torch::Tensor knn = knn_indices(inputs().vertices, model->config().knn);
  batch.input = {inputs().vertices, inputs().rings, batch.source_weights, batch.source_joints, inputs().vertices, inputs().rings,
                 batch.reference_weights, batch.reference_joints, knn, knn};
  batch.target = inputs().vertices * 1.1;
  batch.source_edges = inputs().edges;
  torch::optim::Adam optimizer(stage_parameters(model, stage), torch::optim::AdamOptions(stage.learning_rate));
  for (auto _ : state) benchmark::DoNotOptimize(training_step(model, optimizer, batch, stage, 1.0).total.data_ptr());
  state.SetItemsProcessed(state.iterations() * kBatch);
}
BENCHMARK(BM_TrainingStep)->Args({2, 1000, 1})->Args({2, 1000, 2})->Args({2, 1000, 3})->Unit(benchmark::kMillisecond);

/// The machine's dense matmul rate, the yardstick for the networks' FLOPs.
void BM_Matmul512(benchmark::State& state) {
  set_threads(state);
  const torch::Tensor a = torch::randn({512, 512}), b = torch::randn({512, 512});
  for (auto _ : state) benchmark::DoNotOptimize(torch::mm(a, b).data_ptr());
  state.counters["GFLOPs"] = benchmark::Counter(2.0 * 512 * 512 * 512 * static_cast<double>(state.iterations()) / 1e9, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Matmul512)->Args({1, 0})->Args({2, 0})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace skinpose
