#include "skinpose/infer/rig_prediction.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "skinpose/infer/facing.h"
#include "skinpose/infer/user_frame.h"
#include "skinpose/mesh/geometry.h"
#include "skinpose/mesh/layer_weights.h"
#include "skinpose/mesh/weight_diffusion.h"
#include "skinpose/mesh/weight_support.h"
#include "skinpose/mesh/weld.h"

namespace skinpose {

namespace {

Rig empty_rig(const NetworkConfig& config, const NetworkRig& rig, const Eigen::Vector3f& centre) {
  Rig out;
  out.joint_names = config.skeleton.joint_names();
  out.joint_parents = config.skeleton.joint_parents();
  out.joints = (rig.joints.rowwise() + centre.transpose()).eval();
  return out;
}

}  // namespace

NetworkRig run_rigging_net(PoseNetworks& networks, const NetworkMesh& mesh) { return std::move(networks.rig({&mesh.input}).front()); }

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

NetworkRig skinning_rig(const NetworkRig& rig, const NetworkMesh& mesh, float lambda) {
  const Mesh& surface = mesh.simplified.mesh;
  const float radius = kWeightSupportRadius * static_cast<float>(std::sqrt(surface_area(surface)));
  NetworkRig out{restrict_to_surface_support(rig.weights, surface, radius), rig.joints};
  if (lambda != 0.0f) out.weights = diffuse_vertex_values(out.weights, surface.triangles, lambda);
  return out;
}

Rig network_resolution_rig(const NetworkConfig& config, const NetworkMesh& mesh, const NetworkRig& rig) {
  Rig out = empty_rig(config, rig, mesh.centre);
  set_sparse_weights(out, rig.weights, config.sparse_top_k);
  return out;
}

Rig full_resolution_rig(const NetworkConfig& config, const Mesh& mesh, const NetworkMesh& prepared, const NetworkRig& rig,
                        const SubsetInterpolator& interpolator) {
  Rig out = empty_rig(config, rig, prepared.centre);
  set_sparse_weights(out, interpolator.interpolate(rig.weights), config.sparse_top_k);
  if (mesh.vertex_count() > 0) {
    give_layers_the_weights_beneath(mesh, kLayerDistance * bounding_box(mesh.vertices).extent().maxCoeff(), out.vertex_joints, out.vertex_weights);
  }
  return out;
}

Rig predict_rig(PoseNetworks& networks, const Mesh& file_mesh, const std::string& name, const FrameOptions& frame_options, float weight_diffusion) {
  PreparedMesh prepared = prepare_mesh(file_mesh, frame_options, networks.config(), name);
  const NetworkRig network_rig = std::move(rig_facing_forward(networks, {&prepared}, frame_options.detect_facing).front());
  const SubsetInterpolator interpolator(prepared.welded.mesh, prepared.network.simplified.kept_vertices);
  const Rig rig = full_resolution_rig(networks.config(), prepared.welded.mesh, prepared.network, skinning_rig(network_rig, prepared.network, weight_diffusion), interpolator);
  return from_canonical(prepared.frame, unweld(rig, prepared.welded.original_to_welded));
}

}  // namespace skinpose
