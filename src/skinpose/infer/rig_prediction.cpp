#include "skinpose/infer/rig_prediction.h"

#include <algorithm>
#include <numeric>

#include <torch/nn/module.h>
#include <torch/types.h>
#include <torch/utils.h>

#include "skinpose/infer/user_frame.h"
#include "skinpose/nn/mesh_topology.h"
#include "skinpose/mesh/weight_diffusion.h"
#include "skinpose/mesh/weld.h"

namespace skinpose {

namespace {

Rig empty_rig(const NetworkConfig& config, const NetworkRig& rig, const Eigen::Vector3f& centre) {
  Rig out;
  out.joint_names = config.joint_names;
  out.joint_parents = config.joint_parents;
  const VertexValues joints = tensor_values(rig.joints[0]);
  out.joints = (joints.rowwise() + centre.transpose()).eval();
  return out;
}

}  // namespace

NetworkRig run_rigging_net(SkinposeModel& model, const NetworkMesh& mesh) {
  const torch::NoGradGuard no_grad;
  const torch::Device device = model->parameters().front().device();
  const RigPrediction prediction = model->rigging->forward(mesh.vertices.to(device), mesh.rings.to(device), mesh.knn.to(device));
  return {prediction.weights.cpu(), prediction.joints.cpu()};
}

void set_sparse_weights(Rig& rig, const VertexValues& dense, int k) {
  const auto vertices = dense.rows();
  const int slots = std::min<int>(k, static_cast<int>(dense.cols()));
  rig.vertex_joints = JointIndices::Zero(vertices, slots);
  rig.vertex_weights = JointWeights::Zero(vertices, slots);
  std::vector<int> order(static_cast<std::size_t>(dense.cols()));
  for (Eigen::Index v = 0; v < vertices; ++v) {
    std::iota(order.begin(), order.end(), 0);
    std::partial_sort(order.begin(), order.begin() + slots, order.end(), [&](int a, int b) { return dense(v, a) > dense(v, b); });
    float total = 0;
    for (int s = 0; s < slots; ++s) total += std::max(0.0f, dense(v, order[static_cast<std::size_t>(s)]));
    if (total <= 0) {
      rig.vertex_weights(v, 0) = 1.0f;
      continue;
    }
    for (int s = 0; s < slots; ++s) {
      rig.vertex_joints(v, s) = order[static_cast<std::size_t>(s)];
      rig.vertex_weights(v, s) = std::max(0.0f, dense(v, order[static_cast<std::size_t>(s)])) / total;
    }
  }
}

NetworkRig diffused(const NetworkRig& rig, const NetworkMesh& mesh, float lambda) {
  if (lambda == 0.0f) return rig;
  VertexValues weights = diffuse_vertex_values(tensor_values(rig.weights[0]), mesh.simplified.mesh.triangles, lambda);
  const torch::Tensor tensor = torch::from_blob(weights.data(), {1, weights.rows(), weights.cols()}, torch::kFloat32).clone();
  return {tensor, rig.joints};
}

Rig network_resolution_rig(const NetworkConfig& config, const NetworkMesh& mesh, const NetworkRig& rig) {
  Rig out = empty_rig(config, rig, mesh.centre);
  set_sparse_weights(out, tensor_values(rig.weights[0]), config.sparse_top_k);
  return out;
}

Rig full_resolution_rig(const NetworkConfig& config, const NetworkMesh& prepared, const NetworkRig& rig,
                        const SubsetInterpolator& interpolator) {
  Rig out = empty_rig(config, rig, prepared.centre);
  set_sparse_weights(out, interpolator.interpolate(tensor_values(rig.weights[0])), config.sparse_top_k);
  return out;
}

Rig predict_rig(SkinposeModel& model, const Mesh& file_mesh, const std::string& name, const FrameOptions& frame_options, float weight_diffusion) {
  const CanonicalFrame frame = canonical_frame(file_mesh, frame_options, name);
  const WeldedMesh welded = weld_vertices(to_canonical(frame, file_mesh));  // seams are one surface point
  const NetworkMesh prepared = prepare_network_mesh(welded.mesh, model->config(), name);
  const SubsetInterpolator interpolator(welded.mesh, prepared.simplified.kept_vertices);
  const Rig rig = full_resolution_rig(model->config(), prepared, diffused(run_rigging_net(model, prepared), prepared, weight_diffusion), interpolator);
  return from_canonical(frame, unweld(rig, welded.original_to_welded));
}

}  // namespace skinpose
