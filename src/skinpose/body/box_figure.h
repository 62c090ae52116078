#pragma once
/// \file box_figure.h
/// A body rebuilt from boxes, the way game characters are built (minetest's player, the
/// maidroid): each part of a base body becomes one box fitted to that part's vertices, moved
/// rigidly by the part's first joint. The joints inside a part do not bend it, so the figure
/// poses like a rig of few bones while its skeleton stays the 24 joints. Training on such
/// figures teaches the rig what a box figure's parts are (issue 12 §2); MakeHuman's smooth
/// bodies alone do not.

#include <memory>
#include <string>
#include <vector>

#include "skinpose/body/body_model.h"

namespace skinpose {

enum class BoxLayout {
  coarse,  ///< 6 boxes: head, trunk, arms, legs (minetest's player)
  fine,    ///< 15 boxes: head, chest, belly, and each limb in three
};

/// "boxes" or "fine-boxes", as body specs name them.
std::string_view box_layout_name(BoxLayout layout);

/// The parts of a layout: each a list of joints, its first (the part's top-most) the one
/// that moves it.
const std::vector<std::vector<int>>& box_layout_parts(BoxLayout layout);

class BoxFigureBody final : public BodyModel {
 public:
  /// Boxes fitted to `base`'s parts (a base vertex belongs to the part of its heaviest joint),
  /// each a cube subdivided so that the figure has about `vertices` vertices (0: n = 6,
  /// 218 vertices a box). Throws InvalidInputError when a part has no base vertex.
  BoxFigureBody(std::shared_ptr<const BodyModel> base, BoxLayout layout, int vertices = 0);

  std::string description() const override;
  const Skeleton& skeleton() const override { return human_skeleton(); }
  const Triangles& triangles() const override { return triangles_; }
  const JointIndices& vertex_joints() const override { return vertex_joints_; }
  const JointWeights& vertex_weights() const override { return vertex_weights_; }
  std::vector<float> sample_shape(Random& random) const override { return base_->sample_shape(random); }
  nlohmann::json shape_to_json(const std::vector<float>& shape) const override;
  std::vector<float> shape_from_json(const nlohmann::json& json) const override;
  /// The base body in that shape, each part replaced by its box (the joints are the base's).
  ShapedBody shaped(const std::vector<float>& shape) const override;
  /// Rigid parts: the rotations of joints inside a part are dropped, then LBS.
  PosedBody posed(const ShapedBody& body, const Pose& pose) const override;
  /// Restyling scales a box about its part's first joint but the joints inside it by their
  /// own parts, which would leave those joints outside the box.
  bool restylable() const override { return false; }
  const std::vector<Pose>& pose_library() const override { return base_->pose_library(); }
  const std::vector<Pose>& held_out_poses() const override { return base_->held_out_poses(); }

  /// n, the quads along each edge of a box side: a box has 6·n² + 2 vertices.
  int box_subdivisions() const { return subdivisions_; }

 private:
  std::shared_ptr<const BodyModel> base_;
  BoxLayout layout_;
  int subdivisions_ = 6;
  /// base_part_vertices_[p]: the base vertices the box of part p is fitted to
  std::vector<std::vector<int>> base_part_vertices_;
  /// the unit cube's grid, [0,1]³, one copy per part in the figure's vertices
  Vertices unit_box_;
  std::vector<bool> bends_;  ///< [24] whether a joint's rotation is kept (it starts a part or lies outside all)
  Triangles triangles_;
  JointIndices vertex_joints_;
  JointWeights vertex_weights_;
};

}  // namespace skinpose
