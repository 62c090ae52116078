#include "skinpose/train/training_batch.h"

#include "skinpose/mesh/geometry.h"
#include "skinpose/nn/knn.h"
#include "skinpose/nn/mesh_topology.h"

namespace skinpose {

namespace {

torch::Tensor centred(const Vertices& vertices, const Eigen::Vector3f& centre) {
  return vertex_tensor(Vertices(vertices.rowwise() - centre.transpose()));
}

torch::Tensor dense_weights(const Rig& rig, int joint_count) {
  torch::Tensor dense = torch::zeros({rig.vertex_count(), joint_count});
  auto out = dense.accessor<float, 2>();
  for (int v = 0; v < rig.vertex_count(); ++v) {
    for (Eigen::Index k = 0; k < rig.vertex_weights.cols(); ++k) out[v][rig.vertex_joints(v, k)] += rig.vertex_weights(v, k);
  }
  return dense;
}

}  // namespace

TrainingBatch TrainingBatch::to(const torch::Device& device) const {
  TrainingBatch moved = *this;
  for (torch::Tensor* t : {&moved.input.source_vertices, &moved.input.source_rings, &moved.input.source_weights, &moved.input.source_joints,
                           &moved.input.reference_vertices, &moved.input.reference_rings, &moved.input.reference_weights,
                           &moved.input.reference_joints, &moved.input.source_knn, &moved.input.reference_knn, &moved.target, &moved.source_edges, &moved.source_weights,
                           &moved.reference_weights, &moved.source_joints, &moved.reference_joints}) {
    *t = t->to(device);
  }
  return moved;
}

TrainingBatch make_training_batch(const std::vector<TrainingPair>& pairs, int joint_count, int knn) {
  std::vector<torch::Tensor> source, reference, target, source_rings, reference_rings, edges, source_weights, reference_weights,
      source_joints, reference_joints;
  for (const TrainingPair& pair : pairs) {
    const Eigen::Vector3f source_centre = bounding_box(pair.source.vertices).center();
    const Eigen::Vector3f reference_centre = bounding_box(pair.reference.vertices).center();
    source.push_back(centred(pair.source.vertices, source_centre));
    reference.push_back(centred(pair.reference.vertices, reference_centre));
    target.push_back(centred(pair.target.vertices, bounding_box(pair.target.vertices).center()));
    source_rings.push_back(ring_neighbors(pair.source.vertices, pair.source.triangles));
    reference_rings.push_back(ring_neighbors(pair.reference.vertices, pair.reference.triangles));
    edges.push_back(edge_tensor(pair.source.triangles));
    source_weights.push_back(dense_weights(pair.source_rig, joint_count));
    reference_weights.push_back(dense_weights(pair.reference_rig, joint_count));
    source_joints.push_back(centred(pair.source_rig.joints, source_centre));
    reference_joints.push_back(centred(pair.reference_rig.joints, reference_centre));
  }
  TrainingBatch batch;
  batch.input.source_vertices = torch::stack(source);
  batch.input.reference_vertices = torch::stack(reference);
  batch.input.source_rings = stack_rings(source_rings);
  batch.input.reference_rings = stack_rings(reference_rings);
  batch.source_weights = batch.input.source_weights = torch::stack(source_weights);
  batch.reference_weights = batch.input.reference_weights = torch::stack(reference_weights);
  batch.source_joints = batch.input.source_joints = torch::stack(source_joints);
  batch.reference_joints = batch.input.reference_joints = torch::stack(reference_joints);
  batch.target = torch::stack(target);
  // The positions' kNN is the same for every first layer: made here, off the training thread.
  batch.input.source_knn = knn_indices(batch.input.source_vertices, knn);
  batch.input.reference_knn = knn_indices(batch.input.reference_vertices, knn);
  batch.source_edges = torch::stack(edges);
  return batch;
}

}  // namespace skinpose
