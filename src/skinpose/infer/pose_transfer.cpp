#include "skinpose/infer/pose_transfer.h"

#include <torch/nn/module.h>
#include <torch/types.h>
#include <torch/utils.h>

#include "skinpose/body/skinning_fit.h"
#include "skinpose/infer/network_mesh.h"
#include "skinpose/infer/rig_prediction.h"
#include "skinpose/infer/user_frame.h"
#include "skinpose/mesh/weld.h"

namespace skinpose {

namespace {

Vertices to_vertices(const torch::Tensor& tensor) {
  const torch::Tensor t = tensor.to(torch::kCPU, torch::kFloat32).contiguous();
  Vertices vertices(t.size(0), 3);
  std::copy_n(t.data_ptr<float>(), t.numel(), vertices.data());
  return vertices;
}

}  // namespace

PoseTransferResult transfer_pose(SkinposeModel& model, const Mesh& source_file, const Mesh& reference_file, const PoseTransferOptions& options) {
  const NetworkConfig& config = model->config();
  const CanonicalFrame source_frame = canonical_frame(source_file, options.source_frame, options.source_name);
  const CanonicalFrame reference_frame = canonical_frame(reference_file, options.reference_frame, options.reference_name);
  // Seam-split copies of a vertex (glTF, FBX) are one point of the surface for the networks.
  const WeldedMesh source_welded = weld_vertices(to_canonical(source_frame, source_file));
  const WeldedMesh reference_welded = weld_vertices(to_canonical(reference_frame, reference_file));
  const Mesh& source = source_welded.mesh;
  const Mesh& reference = reference_welded.mesh;
  const NetworkMesh s = prepare_network_mesh(source, config, options.source_name);
  const NetworkMesh r = prepare_network_mesh(reference, config, options.reference_name);
  const NetworkRig source_rig = run_rigging_net(model, s);
  const NetworkRig reference_rig = run_rigging_net(model, r);

  torch::Tensor predicted;
  {
    const torch::NoGradGuard no_grad;
    const torch::Device device = model->parameters().front().device();
    TransferInput input;
    input.source_vertices = s.vertices.to(device);
    input.source_rings = s.rings.to(device);
    input.source_knn = s.knn.to(device);
    input.source_weights = source_rig.weights.to(device);
    input.source_joints = source_rig.joints.to(device);
    input.reference_vertices = r.vertices.to(device);
    input.reference_rings = r.rings.to(device);
    input.reference_knn = r.knn.to(device);
    input.reference_weights = reference_rig.weights.to(device);
    input.reference_joints = reference_rig.joints.to(device);
    predicted = model->transfer->forward(input)[0];  // [V',3], network frame
  }

  PoseTransferResult result;
  const SubsetInterpolator source_interpolator(source, s.simplified.kept_vertices);
  result.source_rig = full_resolution_rig(config, s, source_rig, source_interpolator);
  result.reference_rig = full_resolution_rig(config, r, reference_rig, SubsetInterpolator(reference, r.simplified.kept_vertices));

  // Everything below is in the source's canonical frame; the network frame differs by s.centre only.
  const Vertices kept_posed = (to_vertices(predicted).rowwise() + s.centre.transpose()).eval();
  const Rig kept_rig = network_resolution_rig(config, s, source_rig);
  result.transforms = fit_joint_transforms(s.simplified.mesh.vertices, kept_posed, kept_rig.vertex_joints, kept_rig.vertex_weights,
                                           config.joint_parents);
  const Vertices skinned = skin_vertices(source.vertices, result.source_rig.vertex_joints, result.source_rig.vertex_weights, result.transforms);
  VertexValues residual(kept_posed.rows(), 3);
  for (Eigen::Index k = 0; k < kept_posed.rows(); ++k) residual.row(k) = kept_posed.row(k) - skinned.row(s.simplified.kept_vertices[static_cast<std::size_t>(k)]);
  result.posed = source_file;
  result.posed.skin.reset();
  const Vertices posed = skinned + source_interpolator.interpolate(residual);
  result.posed.vertices = from_canonical(source_frame, unweld(posed, source_welded.original_to_welded));
  result.source_rig = from_canonical(source_frame, unweld(result.source_rig, source_welded.original_to_welded));
  result.reference_rig = from_canonical(reference_frame, unweld(result.reference_rig, reference_welded.original_to_welded));
  result.transforms = from_canonical(source_frame, result.transforms);
  return result;
}

}  // namespace skinpose
