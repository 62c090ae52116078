#include "skinpose/body/box_figure.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "skinpose/rig/lbs.h"
#include "skinpose/rig/skeleton.h"
#include "skinpose/util/error.h"

namespace skinpose {

namespace {

std::vector<std::vector<int>> parts_by_name(const std::vector<std::vector<std::string_view>>& names) {
  std::vector<std::vector<int>> parts;
  for (const auto& part : names) {
    std::vector<int>& joints = parts.emplace_back();
    for (const std::string_view name : part) joints.push_back(human_skeleton().index(name));
  }
  return parts;
}

/// The cube [0,1]³ with each side a grid of n × n quads, shared edges welded, triangles
/// facing out.
void subdivided_unit_box(int n, Vertices& vertices, Triangles& triangles) {
  std::map<std::array<int, 3>, int> index_of;
  std::vector<Eigen::Vector3f> points;
  std::vector<Eigen::Vector3i> faces;
  const auto vertex = [&](const std::array<int, 3>& grid) {
    const auto [it, inserted] = index_of.try_emplace(grid, static_cast<int>(points.size()));
    if (inserted) points.emplace_back(Eigen::Vector3f(static_cast<float>(grid[0]), static_cast<float>(grid[1]), static_cast<float>(grid[2])) / static_cast<float>(n));
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (const int side : {0, n}) {
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          std::array<int, 4> quad{};
          const std::array<std::array<int, 2>, 4> corners{{{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}}};
          for (int c = 0; c < 4; ++c) {
            std::array<int, 3> grid{};
            grid[static_cast<std::size_t>(axis)] = side;
            grid[static_cast<std::size_t>(u)] = corners[static_cast<std::size_t>(c)][0];
            grid[static_cast<std::size_t>(v)] = corners[static_cast<std::size_t>(c)][1];
            quad[static_cast<std::size_t>(c)] = vertex(grid);
          }
          faces.emplace_back(quad[0], quad[1], quad[2]);
          faces.emplace_back(quad[0], quad[2], quad[3]);
        }
      }
    }
  }
  vertices.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t p = 0; p < points.size(); ++p) vertices.row(static_cast<Eigen::Index>(p)) = points[p].transpose();
  const Eigen::Vector3f centre = Eigen::Vector3f::Constant(0.5f);
  triangles.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    Eigen::Vector3i face = faces[f];
    const Eigen::Vector3f a = points[static_cast<std::size_t>(face[0])], b = points[static_cast<std::size_t>(face[1])],
                          c = points[static_cast<std::size_t>(face[2])];
    if ((b - a).cross(c - a).dot((a + b + c) / 3.0f - centre) < 0.0f) std::swap(face[1], face[2]);
    triangles.row(static_cast<Eigen::Index>(f)) = face.transpose();
  }
}

/// A part's box frame: the first axis from its joint towards its vertices (a limb's length,
/// the trunk's height), the second the body's front (+Z) or, for a part that points forward
/// (a foot), up (+Y), made orthogonal; the third completes a right-handed frame.
Eigen::Matrix3f part_axes(const Eigen::Vector3f& joint, const Vertices& vertices, const std::vector<int>& members) {
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
  for (const int v : members) centroid += vertices.row(v).transpose();
  centroid /= static_cast<float>(members.size());
  Eigen::Vector3f along = centroid - joint;
  if (along.norm() < 1e-4f) along = Eigen::Vector3f::UnitY();
  along.normalize();
  Eigen::Vector3f across = std::abs(along.z()) < 0.7f ? Eigen::Vector3f::UnitZ() : Eigen::Vector3f::UnitY();
  across = (across - across.dot(along) * along).normalized();
  Eigen::Matrix3f axes;
  axes.col(0) = along;
  axes.col(1) = across;
  axes.col(2) = along.cross(across);
  return axes;
}

}  // namespace

std::string_view box_layout_name(BoxLayout layout) { return layout == BoxLayout::coarse ? "boxes" : "fine-boxes"; }

const std::vector<std::vector<int>>& box_layout_parts(BoxLayout layout) {
  static const std::vector<std::vector<int>> coarse = parts_by_name({
      {"neck", "head"},
      {"pelvis", "spine1", "spine2", "spine3", "left_collar", "right_collar"},
      {"left_shoulder", "left_elbow", "left_wrist", "left_hand"},
      {"right_shoulder", "right_elbow", "right_wrist", "right_hand"},
      {"left_hip", "left_knee", "left_ankle", "left_foot"},
      {"right_hip", "right_knee", "right_ankle", "right_foot"},
  });
  static const std::vector<std::vector<int>> fine = parts_by_name({
      {"neck", "head"},
      {"spine2", "spine3", "left_collar", "right_collar"},
      {"pelvis", "spine1"},
      {"left_shoulder"}, {"right_shoulder"}, {"left_elbow"}, {"right_elbow"},
      {"left_wrist", "left_hand"}, {"right_wrist", "right_hand"},
      {"left_hip"}, {"right_hip"}, {"left_knee"}, {"right_knee"},
      {"left_ankle", "left_foot"}, {"right_ankle", "right_foot"},
  });
  return layout == BoxLayout::coarse ? coarse : fine;
}

BoxFigureBody::BoxFigureBody(std::shared_ptr<const BodyModel> base, BoxLayout layout, int vertices)
    : base_(std::move(base)), layout_(layout) {
  if (base_->skeleton() != human_skeleton()) {
    throw InvalidInputError(fmt::format("{}: box figures are built on a human body, not on {}", box_layout_name(layout_), base_->description()));
  }
  const std::vector<std::vector<int>>& parts = box_layout_parts(layout_);
  const auto part_count = static_cast<int>(parts.size());
  if (vertices > 0) {
    // A box has 6n² + 2 vertices.
    const double per_box = static_cast<double>(vertices) / part_count;
    subdivisions_ = std::max(1, static_cast<int>(std::lround(std::sqrt(std::max(0.0, per_box - 2.0) / 6.0))));
  }
  std::vector<int> part_of_joint(human_skeleton().joint_count(), -1);
  bends_.assign(human_skeleton().joint_count(), true);
  for (int p = 0; p < part_count; ++p) {
    for (std::size_t k = 0; k < parts[static_cast<std::size_t>(p)].size(); ++k) {
      const int joint = parts[static_cast<std::size_t>(p)][k];
      part_of_joint[static_cast<std::size_t>(joint)] = p;
      bends_[static_cast<std::size_t>(joint)] = k == 0;
    }
  }
  base_part_vertices_.assign(static_cast<std::size_t>(part_count), {});
  const JointIndices& joints = base_->vertex_joints();
  const JointWeights& weights = base_->vertex_weights();
  for (Eigen::Index v = 0; v < weights.rows(); ++v) {
    Eigen::Index heaviest = 0;
    weights.row(v).maxCoeff(&heaviest);
    const int part = part_of_joint[static_cast<std::size_t>(joints(v, heaviest))];
    if (part >= 0) base_part_vertices_[static_cast<std::size_t>(part)].push_back(static_cast<int>(v));
  }
  for (int p = 0; p < part_count; ++p) {
    if (base_part_vertices_[static_cast<std::size_t>(p)].empty()) {
      throw InvalidInputError(fmt::format("{}: no body vertex belongs to the part of joint '{}'", box_layout_name(layout_),
                                          human_skeleton().name(parts[static_cast<std::size_t>(p)][0])));
    }
  }

  Triangles box_triangles;
  subdivided_unit_box(subdivisions_, unit_box_, box_triangles);
  const auto box_vertices = static_cast<int>(unit_box_.rows());
  triangles_.resize(box_triangles.rows() * part_count, 3);
  vertex_joints_ = JointIndices::Zero(box_vertices * part_count, weights.cols());
  vertex_weights_ = JointWeights::Zero(box_vertices * part_count, weights.cols());
  for (int p = 0; p < part_count; ++p) {
    triangles_.middleRows(box_triangles.rows() * p, box_triangles.rows()) = box_triangles.array() + box_vertices * p;
    vertex_joints_.middleRows(box_vertices * p, box_vertices).col(0).setConstant(parts[static_cast<std::size_t>(p)][0]);
    vertex_weights_.middleRows(box_vertices * p, box_vertices).col(0).setOnes();
  }
}

std::string BoxFigureBody::description() const {
  return fmt::format("{}:{} ({} boxes of {} vertices)", box_layout_name(layout_), base_->description(), base_part_vertices_.size(), unit_box_.rows());
}

nlohmann::json BoxFigureBody::shape_to_json(const std::vector<float>& shape) const { return base_->shape_to_json(shape); }

std::vector<float> BoxFigureBody::shape_from_json(const nlohmann::json& json) const { return base_->shape_from_json(json); }

ShapedBody BoxFigureBody::shaped(const std::vector<float>& shape) const {
  const ShapedBody base = base_->shaped(shape);
  const std::vector<std::vector<int>>& parts = box_layout_parts(layout_);
  const auto box_vertices = unit_box_.rows();
  ShapedBody body;
  body.joints = base.joints;
  body.vertices.resize(box_vertices * static_cast<Eigen::Index>(parts.size()), 3);
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const Eigen::Vector3f joint = base.joints.row(parts[p][0]).transpose();
    const std::vector<int>& members = base_part_vertices_[p];
    const Eigen::Matrix3f axes = part_axes(joint, base.vertices, members);
    Eigen::Vector3f low = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
    Eigen::Vector3f high = -low;
    for (const int v : members) {
      const Eigen::Vector3f local = axes.transpose() * (base.vertices.row(v).transpose() - joint);
      low = low.cwiseMin(local);
      high = high.cwiseMax(local);
    }
    // A part of one or two vertices still gets a box with some thickness (1 cm).
    const Eigen::Vector3f thin = ((high - low).array() < 0.01f).cast<float>().matrix() * 0.005f;
    low -= thin;
    high += thin;
    for (Eigen::Index i = 0; i < box_vertices; ++i) {
      const Eigen::Vector3f local = low + unit_box_.row(i).transpose().cwiseProduct(high - low);
      body.vertices.row(box_vertices * static_cast<Eigen::Index>(p) + i) = (joint + axes * local).transpose();
    }
  }
  return body;
}

PosedBody BoxFigureBody::posed(const ShapedBody& body, const Pose& pose) const {
  std::vector<Eigen::Matrix3f> rotations = pose.rotations;
  for (int j = 0; j < human_skeleton().joint_count(); ++j) {
    if (!bends_[static_cast<std::size_t>(j)]) rotations[static_cast<std::size_t>(j)].setIdentity();
  }
  const Transforms transforms = skinning_transforms(body.joints, human_skeleton().joint_parents(), rotations);
  return {skin_vertices(body.vertices, vertex_joints_, vertex_weights_, transforms), posed_joints(body.joints, transforms)};
}

}  // namespace skinpose
