#pragma once
/// \file quadruped_body.h
/// The procedural quadruped as a BodyModel (issue 17). Its template surface is made once, at
/// the mean shape: the zero set of the skeleton's smooth union of tapered capsules
/// (quadruped_skeleton.h), meshed by marching tetrahedra (mesh/isosurface.h), its largest
/// piece simplified to the network resolution, and skinned by bone heat (mesh/bone_weights.h).
/// Every other shape moves the template's vertices with their bones: each vertex keeps, per
/// joint it is weighted to, where along the bone it sits and its offset from the axis, which
/// follow the shape's bone and scale with its radius, blended by the weights. So all shapes
/// share one topology and one set of weights, as SMPL's and SMAL's do.
///
/// Its "native" skinning (the test protocol's) is the other method of bone_weights.h,
/// geodesic falloff, on the same surface; its own pose space is quadruped_poses.h.

#include <cstdint>

#include "skinpose/body/body_model.h"
#include "skinpose/body/quadruped_skeleton.h"

namespace skinpose {

/// The template's vertex count at full resolution.
inline constexpr int kQuadrupedFullVertexCount = 5000;

class QuadrupedBody final : public BodyModel {
 public:
  /// `vertices` 0: full resolution. `subset_seed` ≠ 0 simplifies a jittered copy, so each
  /// seed keeps another vertex subset (body_model.h).
  explicit QuadrupedBody(int vertices = 0, std::uint64_t subset_seed = 0);

  std::string description() const override;
  const Skeleton& skeleton() const override { return quadruped_skeleton(); }
  const Triangles& triangles() const override { return triangles_; }
  const JointIndices& vertex_joints() const override { return heat_.joints; }
  const JointWeights& vertex_weights() const override { return heat_.weights; }
  std::vector<float> sample_shape(Random& random) const override;
  std::vector<float> sample_held_out_shape(Random& random) const override;
  nlohmann::json shape_to_json(const std::vector<float>& shape) const override;
  std::vector<float> shape_from_json(const nlohmann::json& json) const override;
  ShapedBody shaped(const std::vector<float>& shape) const override;
  PosedBody posed(const ShapedBody& body, const Pose& pose) const override;
  /// Posed with the geodesic weights, every joint turned at random by up to
  /// `perturbation_degrees` about a random axis.
  PosedBody posed_natively(const ShapedBody& body, const Pose& pose, float perturbation_degrees, Random& random) const override;
  bool has_native_skinning() const override { return true; }
  std::optional<Pose> sample_own_pose(Random& random, bool held_out, std::string* source) const override;

  /// The geodesic weights of the native posing.
  const BoneWeights& native_weights() const { return geodesic_; }

 private:
  Triangles triangles_;
  BoneWeights heat_;
  BoneWeights geodesic_;
  QuadrupedFrame template_frame_;
  // Per vertex and weight slot [V,K]: where the vertex sits along the slot's bone (0–1) and
  // its offset from the bone's axis at that point, over the radius there.
  Eigen::MatrixXf along_;
  std::vector<Eigen::Vector3f> offsets_;  // [V·K]
};

}  // namespace skinpose
