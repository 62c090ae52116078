#pragma once
/// \file makehuman_body.h
/// The MakeHuman body as a BodyModel: shaped by the targets, rigged by mapping the default
/// skeleton onto the 24 joints (docs/makehuman_skeleton.md), posed by LBS, in meters.

#include <memory>
#include <string>
#include <vector>

#include "skinpose/body/body_model.h"
#include "skinpose/body/makehuman_data.h"
#include "skinpose/body/makehuman_native_skinning.h"
#include "skinpose/body/makehuman_shape.h"

namespace skinpose {

/// Which MakeHuman bones feed each of the 24 joints.
struct MakeHumanJointMapping {
  /// kept_bones[j]: the bones that start joint j's weight region; every other bone's
  /// weights go to its nearest ancestor in some kept_bones list
  std::vector<std::vector<std::string>> kept_bones;
  /// position_bones[j]: the joint's position is the mean of these bones' head joints
  std::vector<std::vector<std::string>> position_bones;
};
const MakeHumanJointMapping& makehuman_joint_mapping();

/// The BVH poses (file stems) that training never uses: the native test protocol's.
const std::vector<std::string>& makehuman_held_out_pose_names();

/// How much weight the top-4 cut dropped (before renormalising), over the body vertices.
struct WeightTruncation {
  double mean_dropped = 0.0;
  double max_dropped = 0.0;
  int vertices_with_more_than_four = 0;
};

class MakeHumanBody final : public BodyModel {
 public:
  /// `body_vertices`: the subset of body vertices (0..13379) the model works on, ascending,
  /// with `triangles` over that subset; empty for the full body.
  MakeHumanBody(std::shared_ptr<const MakeHumanData> data, std::vector<std::int32_t> body_vertices = {}, Triangles triangles = {});

  std::string description() const override;
  const Skeleton& skeleton() const override { return human_skeleton(); }
  const Triangles& triangles() const override { return triangles_; }
  const JointIndices& vertex_joints() const override { return vertex_joints_; }
  const JointWeights& vertex_weights() const override { return vertex_weights_; }
  std::vector<float> sample_shape(Random& random) const override { return space_.sample(random); }
  nlohmann::json shape_to_json(const std::vector<float>& shape) const override;
  std::vector<float> shape_from_json(const nlohmann::json& json) const override { return space_.from_json(json); }
  ShapedBody shaped(const std::vector<float>& shape) const override;
  PosedBody posed(const ShapedBody& body, const Pose& pose) const override;
  PosedBody posed_natively(const ShapedBody& body, const Pose& pose, float perturbation_degrees, Random& random) const override;
  bool has_native_skinning() const override { return true; }
  const std::vector<Pose>& pose_library() const override { return pose_library_; }
  const std::vector<Pose>& held_out_poses() const override { return held_out_poses_; }

  const MakeHumanShapeSpace& shape_space() const { return space_; }
  const WeightTruncation& weight_truncation() const { return truncation_; }
  /// The body vertex (0..13379) behind each model vertex [V].
  const std::vector<std::int32_t>& body_vertices() const { return body_vertices_; }

 private:
  struct LocalTarget {
    std::vector<std::int32_t> indices;  // into the morphed set
    std::vector<Eigen::Vector3f> deltas;
  };

  std::shared_ptr<const MakeHumanData> data_;
  MakeHumanShapeSpace space_;
  std::vector<std::int32_t> body_vertices_;
  Triangles triangles_;
  JointIndices vertex_joints_;
  JointWeights vertex_weights_;
  WeightTruncation truncation_;
  std::vector<Pose> pose_library_;
  std::vector<Pose> held_out_poses_;
  MakeHumanNativeSkinning native_;
  // The morphed set: the model's vertices first, then the joint-defining vertices.
  std::vector<std::int32_t> morphed_vertices_;
  Vertices morphed_base_;
  std::vector<LocalTarget> targets_;  // one per shape-space rule, restricted to the morphed set
  std::vector<std::vector<std::int32_t>> joint_sources_;  // [24] morphed-set indices averaged per joint
  std::vector<std::vector<float>> joint_source_weights_;  // [24] their weights (sum 1 per joint)
  std::vector<std::vector<std::int32_t>> bone_head_sources_;  // [B] morphed-set indices averaged per bone head
};

}  // namespace skinpose
