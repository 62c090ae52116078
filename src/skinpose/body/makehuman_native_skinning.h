#pragma once
/// \file makehuman_native_skinning.h
/// MakeHuman's own skinning, as a ground truth that is not our 24-joint top-4 LBS
/// (docs/design.md §12): all bones of the default rig (163) with their own weights (normalised per
/// vertex, up to 12 influences), posed by forward kinematics over the bone tree. A 24-joint
/// pose is spread over the fine bones the way a body bends (the spine and neck over their
/// vertebrae, half of each limb's twist into its twist bone), and every bone's rotation can
/// be perturbed on its own.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "skinpose/body/body_model.h"
#include "skinpose/body/makehuman_data.h"
#include "skinpose/body/pose.h"
#include "skinpose/util/random.h"

namespace skinpose {

class MakeHumanNativeSkinning {
 public:
  /// `body_vertices`: the body vertices (0..13379) the model works on, ascending.
  MakeHumanNativeSkinning(const MakeHumanData& data, const std::vector<std::int32_t>& body_vertices);

  int bone_count() const { return static_cast<int>(parents_.size()); }
  /// The MakeHuman joint at the head of each bone [B]; its position is the mean of that
  /// joint's vertices (ShapedBody::bone_heads holds them in this order).
  const std::vector<std::string>& head_joints() const { return head_joints_; }

  /// The world-aligned local rotation of every bone [B] for a 24-joint pose: each bone
  /// takes its region's rotation (the region of its nearest kept ancestor), then the spine
  /// and neck bends are spread and half of the limb twists move into the twist bones, then
  /// each bone turns by a random rotation of up to `perturbation_degrees`.
  std::vector<Eigen::Matrix3d> bone_rotations(const Pose& pose, float perturbation_degrees, Random& random) const;

  /// The body in the pose given by `bone_rotations` [B].
  ///   body.vertices [V,3], body.bone_heads [B,3] rest, meters → posed vertices [V,3] and the
  ///   24 joints [24,3] posed with their position bones
  PosedBody posed(const ShapedBody& body, const std::vector<Eigen::Matrix3d>& bone_rotations) const;

 private:
  std::vector<int> parents_;            // [B], parents precede children, -1 for the root
  std::vector<int> region_;             // [B] the 24-joint region of each bone
  std::vector<std::string> head_joints_;
  std::vector<Eigen::Vector3d> twist_axes_;  // [B] rest direction of each bone
  std::vector<std::vector<int>> bend_chains_;  // bones that share one region's bend evenly
  struct Twist {
    int from;  // the bone whose local rotation gives up half of its twist
    int into;  // the twist bone that takes it: from's child or parent
    int axis;  // the bone whose rest direction is the twist axis
  };
  std::vector<Twist> twists_;
  std::vector<std::vector<int>> position_bones_;  // [24] bones whose heads average to each joint
  std::vector<std::int32_t> weight_offsets_;     // CSR over the model's vertices [V+1]
  std::vector<std::int32_t> weight_bones_;
  std::vector<float> weight_values_;
};

}  // namespace skinpose
