#include "skinpose/nn/torch_networks.h"

#include <torch/utils.h>

#include "skinpose/forward/forward_networks.h"
#include "skinpose/nn/mesh_topology.h"

namespace skinpose {

namespace {

/// Rows of matrices with equal shapes stacked to [B,N,C] on `device`.
torch::Tensor stacked(const std::vector<const FeatureMatrix*>& matrices, const torch::Device& device) {
  std::vector<torch::Tensor> rows;
  for (const FeatureMatrix* m : matrices) {
    rows.push_back(torch::from_blob(const_cast<float*>(m->data()), {m->rows(), m->cols()}, torch::kFloat32));
  }
  return torch::stack(rows).to(device);
}

torch::Tensor stacked_lists(const std::vector<const NeighbourLists*>& lists, const torch::Device& device) {
  std::vector<torch::Tensor> rows;
  for (const NeighbourLists* l : lists) rows.push_back(neighbour_tensor(*l));
  return stack_rings(rows).to(device);  // rings of different widths, padded
}

struct Batch {
  torch::Tensor vertices, rings, knn;
};

Batch batch_of(const std::vector<const NetworkInput*>& meshes, const torch::Device& device) {
  std::vector<const FeatureMatrix*> vertices;
  std::vector<const NeighbourLists*> rings, knn;
  for (const NetworkInput* m : meshes) vertices.push_back(&m->vertices), rings.push_back(&m->rings), knn.push_back(&m->knn);
  return {stacked(vertices, device), stacked_lists(rings, device), stacked_lists(knn, device)};
}

FeatureMatrix matrix_of(const torch::Tensor& tensor) { return tensor_values(tensor); }

}  // namespace

TorchNetworks::TorchNetworks(SkinposeModel model) : model_(std::move(model)) { model_->eval(); }

std::vector<NetworkRig> TorchNetworks::rig(const std::vector<const NetworkInput*>& meshes) {
  const torch::NoGradGuard no_grad;
  const torch::Device device = model_->parameters().front().device();
  const Batch batch = batch_of(meshes, device);
  const RigPrediction prediction = model_->rigging->forward(batch.vertices, batch.rings, batch.knn);
  std::vector<NetworkRig> rigs;
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    const auto b = static_cast<int64_t>(i);
    rigs.push_back({matrix_of(prediction.weights[b]), JointPositions(matrix_of(prediction.joints[b]))});
  }
  return rigs;
}

std::vector<Vertices> TorchNetworks::transfer(const NetworkInput& source, const NetworkRig& source_rig, const std::vector<const NetworkInput*>& references,
                                              const std::vector<NetworkRig>& reference_rigs) {
  const torch::NoGradGuard no_grad;
  const torch::Device device = model_->parameters().front().device();
  const std::vector<const NetworkInput*> sources(references.size(), &source);
  const Batch source_batch = batch_of(sources, device), reference_batch = batch_of(references, device);
  const FeatureMatrix source_joints = source_rig.joints;
  std::vector<const FeatureMatrix*> reference_weights, reference_joints;
  std::vector<FeatureMatrix> joints;
  joints.reserve(reference_rigs.size());
  for (const NetworkRig& rig : reference_rigs) {
    reference_weights.push_back(&rig.weights);
    joints.emplace_back(rig.joints);
  }
  for (const FeatureMatrix& j : joints) reference_joints.push_back(&j);
  TransferInput input;
  input.source_vertices = source_batch.vertices;
  input.source_rings = source_batch.rings;
  input.source_knn = source_batch.knn;
  input.source_weights = stacked(std::vector<const FeatureMatrix*>(references.size(), &source_rig.weights), device);
  input.source_joints = stacked(std::vector<const FeatureMatrix*>(references.size(), &source_joints), device);
  input.reference_vertices = reference_batch.vertices;
  input.reference_rings = reference_batch.rings;
  input.reference_knn = reference_batch.knn;
  input.reference_weights = stacked(reference_weights, device);
  input.reference_joints = stacked(reference_joints, device);
  const torch::Tensor predicted = model_->transfer->forward(input).cpu();
  std::vector<Vertices> posed;
  for (std::size_t i = 0; i < references.size(); ++i) posed.emplace_back(matrix_of(predicted[static_cast<int64_t>(i)]));
  return posed;
}

std::unique_ptr<PoseNetworks> open_networks(const std::filesystem::path& path) {
  try {
    return open_forward_networks(path);
  } catch (const LibTorchModelFileError&) {
    return std::make_unique<TorchNetworks>(load_model(path).model);
  }
}

}  // namespace skinpose
