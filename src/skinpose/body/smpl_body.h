#pragma once
/// \file smpl_body.h
/// A user's own SMPL-layout model (`.npz` with v_template, shapedirs, posedirs, J_regressor,
/// weights, kintree_table, f) as a BodyModel. skinpose never ships an SMPL file.
///   shaped:  v = v_template + shapedirs·β,  J = J_regressor·v
///   posed:   v += posedirs·vec(R_j − I, j = 1..23), then LBS with SMPL's full weights
/// The rig exposes the top-4 weights per vertex, renormalised, as the networks learn them.

#include <filesystem>

#include "skinpose/body/body_model.h"

namespace skinpose {

class SmplBody final : public BodyModel {
 public:
  /// `vertices` > 0 and below the model's count: work on a simplified vertex subset.
  /// `beta_range`: β sampled uniformly in [−range, range]. Throws IoError/ParseError for the
  /// file, InvalidInputError for arrays of the wrong shape or a kintree_table that is not
  /// the 24-joint SMPL tree.
  SmplBody(const std::filesystem::path& path, int vertices = 0, float beta_range = 2.0f);

  std::string description() const override;
  const Skeleton& skeleton() const override { return human_skeleton(); }
  const Triangles& triangles() const override { return triangles_; }
  const JointIndices& vertex_joints() const override { return vertex_joints_; }
  const JointWeights& vertex_weights() const override { return vertex_weights_; }
  std::vector<float> sample_shape(Random& random) const override;
  nlohmann::json shape_to_json(const std::vector<float>& shape) const override;
  std::vector<float> shape_from_json(const nlohmann::json& json) const override;
  ShapedBody shaped(const std::vector<float>& shape) const override;
  PosedBody posed(const ShapedBody& body, const Pose& pose) const override;

  int beta_count() const { return beta_count_; }
  int full_vertex_count() const { return static_cast<int>(template_.rows()); }

 private:
  std::filesystem::path path_;
  float beta_range_;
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
