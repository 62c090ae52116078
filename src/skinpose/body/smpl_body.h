#pragma once
/// \file smpl_body.h
/// A user's own SMPL-layout model (`.npz` with v_template, shapedirs, posedirs, J_regressor,
/// weights, kintree_table, f) as a BodyModel. skinpose never ships an SMPL file.
///   shaped:  v = v_template + shapedirs·β,  J = J_regressor·v
///   posed:   v += posedirs·vec(R_j − I, j = 1..23), then LBS with SMPL's full weights
/// The rig exposes the top-4 weights per vertex, renormalised, as the networks learn them.

#include <filesystem>
#include <optional>

#include "skinpose/body/body_model.h"
#include "skinpose/body/pose_sampler.h"

namespace skinpose {

/// SMPL's humans, or SMAL's animals (Zuffi et al. 2017: the same arrays over 33 joints, or
/// 35 with the ears; posedirs optional). A SMAL file's skeleton is its kintree_table with
/// SMAL's joint names; its axes are turned into ours (Y up, head at +Z) from its rest joints,
/// and its sides named by where they are. It samples its own random poses.
enum class SmplLayout { smpl, smal };

class SmplBody final : public BodyModel {
 public:
  /// `vertices` > 0 and below the model's count: work on a simplified vertex subset.
  /// `beta_range`: β sampled uniformly in [−range, range]. Throws IoError/ParseError for the
  /// file, InvalidInputError for arrays of the wrong shape, an SMPL kintree_table that is not
  /// the human skeleton's tree or a SMAL one that is no tree of 17 to 35 joints.
  SmplBody(const std::filesystem::path& path, int vertices = 0, float beta_range = 2.0f, SmplLayout layout = SmplLayout::smpl);

  std::string description() const override;
  const Skeleton& skeleton() const override { return skeleton_; }
  const Triangles& triangles() const override { return triangles_; }
  const JointIndices& vertex_joints() const override { return vertex_joints_; }
  const JointWeights& vertex_weights() const override { return vertex_weights_; }
  std::vector<float> sample_shape(Random& random) const override;
  nlohmann::json shape_to_json(const std::vector<float>& shape) const override;
  std::vector<float> shape_from_json(const nlohmann::json& json) const override;
  ShapedBody shaped(const std::vector<float>& shape) const override;
  PosedBody posed(const ShapedBody& body, const Pose& pose) const override;
  std::optional<Pose> sample_own_pose(Random& random, bool held_out, std::string* source) const override;

  int beta_count() const { return beta_count_; }
  int full_vertex_count() const { return static_cast<int>(template_.rows()); }

 private:
  std::filesystem::path path_;
  SmplLayout layout_;
  float beta_range_;
  Skeleton skeleton_;
  Eigen::Matrix3f from_file_ = Eigen::Matrix3f::Identity();  // the file's axes to ours (SMAL)
  std::optional<PoseSampler> smal_poses_;
  int beta_count_ = 0;
  Vertices template_;                   // [N,3] full resolution
  Eigen::MatrixXf shape_directions_;    // [3N, B]  row 3v+c
  Eigen::MatrixXf pose_directions_;     // [3V', 207] over the kept vertices
  Eigen::MatrixXf joint_regressor_;     // [J, N]
  Eigen::MatrixXf full_weights_;        // [V', J] over the kept vertices
  std::vector<std::int32_t> kept_;      // [V'] kept vertex indices into the full model
  Triangles triangles_;
  JointIndices vertex_joints_;
  JointWeights vertex_weights_;
};

}  // namespace skinpose
