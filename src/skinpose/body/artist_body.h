#pragma once
/// \file artist_body.h
/// A character an artist modelled and skinned (0 A.D.'s people: one skeleton, dozens of
/// meshes) as a body to train on: its own mesh and its own weights, read as our 24 joints
/// (rig/human_bones.h), posed by our samplers. MakeHuman's smooth bodies alone teach the
/// rigging network MakeHuman; game characters are built otherwise (issue 38 §3).
///
/// Its limbs are first turned to the base body's rest pose (bone_alignment.h: a T-posed
/// figure's arms come down), so that a sampled or captured pose means the same on both.
/// Its one shape is scaled to a drawn height.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "skinpose/body/body_model.h"

namespace skinpose {

class ArtistBody final : public BodyModel {
 public:
  /// `file`: a skinned mesh whose skeleton names a person's limbs, read in the axes its
  /// skeleton gives, its seams welded, simplified to at most `vertices` (0: as modelled).
  /// `base`: the body whose rest pose its limbs are turned to and whose pose library it
  /// shares. Throws InvalidInputError naming the file when its skeleton is not a person's.
  ArtistBody(const std::filesystem::path& file, std::shared_ptr<const BodyModel> base, int vertices = 0);

  std::string description() const override;
  const Skeleton& skeleton() const override;
  const Triangles& triangles() const override { return triangles_; }
  const JointIndices& vertex_joints() const override { return vertex_joints_; }
  const JointWeights& vertex_weights() const override { return vertex_weights_; }
  /// One number: the body's height in meters, drawn in [1.5, 1.95].
  std::vector<float> sample_shape(Random& random) const override;
  nlohmann::json shape_to_json(const std::vector<float>& shape) const override;
  std::vector<float> shape_from_json(const nlohmann::json& json) const override;
  ShapedBody shaped(const std::vector<float>& shape) const override;
  PosedBody posed(const ShapedBody& body, const Pose& pose) const override;
  /// Its proportions are the artist's; restyling is the MakeHuman bodies' variety.
  bool restylable() const override { return false; }
  const std::vector<Pose>& pose_library() const override { return base_->pose_library(); }
  const std::vector<Pose>& held_out_poses() const override { return base_->held_out_poses(); }

 private:
  std::filesystem::path file_;
  std::shared_ptr<const BodyModel> base_;
  Vertices rest_;          ///< [V,3] meters, Y up, facing +Z, in the base's rest pose
  JointPositions joints_;  ///< [24,3]
  float height_ = 1;       ///< rest_'s extent along Y
  Triangles triangles_;
  JointIndices vertex_joints_;
  JointWeights vertex_weights_;
};

/// The artist meshes under `folder` (`*.pmd`, `*.glb`, `*.gltf`, `*.fbx`, `*.dae`, any depth,
/// sorted), less those whose file stem is in `held_out`.
std::vector<std::filesystem::path> artist_meshes(const std::filesystem::path& folder, const std::vector<std::string>& held_out);

}  // namespace skinpose
