#include "skinpose/body/smpl_body.h"

#include <algorithm>
#include <numeric>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "skinpose/body/lbs.h"
#include "skinpose/body/skeleton.h"
#include "skinpose/mesh/simplify.h"
#include "skinpose/util/error.h"
#include "skinpose/util/npz.h"

namespace skinpose {

namespace {

const NpyArray& require(const std::map<std::string, NpyArray>& arrays, const std::string& name, std::size_t dims,
                        const std::string& source) {
  const auto found = arrays.find(name);
  if (found == arrays.end()) throw InvalidInputError(fmt::format("{}: SMPL model has no '{}' array", source, name));
  if (found->second.shape.size() != dims) {
    throw InvalidInputError(fmt::format("{}: '{}' has {} dimensions, expected {}", source, name, found->second.shape.size(), dims));
  }
  return found->second;
}

void require_shape(const NpyArray& array, const std::string& name, std::size_t dim, std::int64_t expected, const std::string& source) {
  if (array.shape[dim] != expected) {
    throw InvalidInputError(fmt::format("{}: '{}' dimension {} is {}, expected {}", source, name, dim, array.shape[dim], expected));
  }
}

}  // namespace

SmplBody::SmplBody(const std::filesystem::path& path, int vertices, float beta_range) : path_(path), beta_range_(beta_range) {
  const std::string source = path.string();
  const auto arrays = read_npz(path);
  const NpyArray& v_template = require(arrays, "v_template", 2, source);
  const std::int64_t n = v_template.shape[0];
  require_shape(v_template, "v_template", 1, 3, source);
  const NpyArray& shapedirs = require(arrays, "shapedirs", 3, source);
  require_shape(shapedirs, "shapedirs", 0, n, source);
  require_shape(shapedirs, "shapedirs", 1, 3, source);
  const NpyArray& posedirs = require(arrays, "posedirs", 3, source);
  require_shape(posedirs, "posedirs", 0, n, source);
  require_shape(posedirs, "posedirs", 1, 3, source);
  const int joint_count = skeleton().joint_count();
  const int pose_features = (joint_count - 1) * 9;
  require_shape(posedirs, "posedirs", 2, pose_features, source);
  const NpyArray& regressor = require(arrays, "J_regressor", 2, source);
  require_shape(regressor, "J_regressor", 0, joint_count, source);
  require_shape(regressor, "J_regressor", 1, n, source);
  const NpyArray& weights = require(arrays, "weights", 2, source);
  require_shape(weights, "weights", 0, n, source);
  require_shape(weights, "weights", 1, joint_count, source);
  const NpyArray& kintree = require(arrays, "kintree_table", 2, source);
  require_shape(kintree, "kintree_table", 0, 2, source);
  require_shape(kintree, "kintree_table", 1, joint_count, source);
  const NpyArray& faces = require(arrays, "f", 2, source);
  require_shape(faces, "f", 1, 3, source);
  for (int j = 1; j < joint_count; ++j) {
    if (static_cast<int>(kintree.values[j]) != skeleton().parent(j)) {
      throw InvalidInputError(fmt::format("{}: kintree_table gives joint {} parent {}, but the SMPL skeleton has {}", source, j,
                                          kintree.values[j], skeleton().parent(j)));
    }
  }
  for (const double value : v_template.values) {
    if (!std::isfinite(value)) throw InvalidInputError(fmt::format("{}: v_template has a non-finite value", source));
  }

  beta_count_ = static_cast<int>(shapedirs.shape[2]);
  template_.resize(n, 3);
  for (std::int64_t i = 0; i < n * 3; ++i) template_.data()[i] = static_cast<float>(v_template.values[i]);
  shape_directions_.resize(n * 3, beta_count_);
  for (std::int64_t r = 0; r < n * 3; ++r) {
    for (int b = 0; b < beta_count_; ++b) shape_directions_(r, b) = static_cast<float>(shapedirs.values[r * beta_count_ + b]);
  }
  joint_regressor_.resize(joint_count, n);
  for (int j = 0; j < joint_count; ++j) {
    for (std::int64_t v = 0; v < n; ++v) joint_regressor_(j, v) = static_cast<float>(regressor.values[j * n + v]);
  }

  Mesh full;
  full.vertices = template_;
  full.triangles.resize(faces.shape[0], 3);
  for (std::int64_t i = 0; i < faces.shape[0] * 3; ++i) {
    const double index = faces.values[i];
    if (index < 0 || index >= static_cast<double>(n)) throw InvalidInputError(fmt::format("{}: face index {} out of range", source, index));
    full.triangles.data()[i] = static_cast<std::int32_t>(index);
  }
  if (vertices > 0 && vertices < n) {
    SimplifiedMesh simplified = simplify_to_vertex_count(full, vertices);
    kept_ = std::move(simplified.kept_vertices);
    triangles_ = std::move(simplified.mesh.triangles);
  } else {
    kept_.resize(static_cast<std::size_t>(n));
    std::iota(kept_.begin(), kept_.end(), 0);
    triangles_ = full.triangles;
  }

  const auto kept = static_cast<Eigen::Index>(kept_.size());
  pose_directions_.resize(kept * 3, pose_features);
  full_weights_.resize(kept, joint_count);
  vertex_joints_ = JointIndices::Zero(kept, 4);
  vertex_weights_ = JointWeights::Zero(kept, 4);
  for (Eigen::Index i = 0; i < kept; ++i) {
    const std::int64_t v = kept_[i];
    for (int c = 0; c < 3; ++c) {
      for (int p = 0; p < pose_features; ++p) pose_directions_(3 * i + c, p) = static_cast<float>(posedirs.values[(v * 3 + c) * pose_features + p]);
    }
    std::vector<int> order(static_cast<std::size_t>(joint_count));
    std::iota(order.begin(), order.end(), 0);
    for (int j = 0; j < joint_count; ++j) full_weights_(i, j) = static_cast<float>(weights.values[v * joint_count + j]);
    std::partial_sort(order.begin(), order.begin() + 4, order.end(),
                      [&](int a, int b) { return full_weights_(i, a) > full_weights_(i, b) || (full_weights_(i, a) == full_weights_(i, b) && a < b); });
    float kept_sum = 0.0f;
    for (int k = 0; k < 4; ++k) kept_sum += full_weights_(i, order[k]);
    if (!(kept_sum > 0.0f)) throw InvalidInputError(fmt::format("{}: vertex {} has no skinning weight", source, v));
    for (int k = 0; k < 4; ++k) {
      vertex_weights_(i, k) = full_weights_(i, order[k]) / kept_sum;
      vertex_joints_(i, k) = vertex_weights_(i, k) > 0.0f ? order[k] : 0;
    }
  }
}

std::string SmplBody::description() const {
  return fmt::format("smpl:{} ({} of {} vertices, {} betas)", path_.string(), kept_.size(), template_.rows(), beta_count_);
}

std::vector<float> SmplBody::sample_shape(Random& random) const {
  std::vector<float> betas(static_cast<std::size_t>(beta_count_));
  for (float& beta : betas) beta = static_cast<float>(random.uniform(-beta_range_, beta_range_));
  return betas;
}

nlohmann::json SmplBody::shape_to_json(const std::vector<float>& shape) const { return nlohmann::json{{"betas", shape}}; }

std::vector<float> SmplBody::shape_from_json(const nlohmann::json& json) const {
  if (!json.is_object() || !json.contains("betas")) throw InvalidInputError("shape: expected {\"betas\": [...]} for an SMPL body");
  auto betas = json.at("betas").get<std::vector<float>>();
  if (static_cast<int>(betas.size()) != beta_count_) {
    throw InvalidInputError(fmt::format("shape: {} betas, the SMPL model has {}", betas.size(), beta_count_));
  }
  return betas;
}

ShapedBody SmplBody::shaped(const std::vector<float>& shape) const {
  if (static_cast<int>(shape.size()) != beta_count_) throw InvalidInputError(fmt::format("shape: {} betas, expected {}", shape.size(), beta_count_));
  const Eigen::VectorXf offsets = shape_directions_ * Eigen::Map<const Eigen::VectorXf>(shape.data(), beta_count_);
  Vertices full = template_;
  full += Eigen::Map<const Vertices>(offsets.data(), template_.rows(), 3);
  ShapedBody body;
  body.joints = joint_regressor_ * full;
  body.vertices.resize(static_cast<Eigen::Index>(kept_.size()), 3);
  for (std::size_t i = 0; i < kept_.size(); ++i) body.vertices.row(static_cast<Eigen::Index>(i)) = full.row(kept_[i]);
  return body;
}

PosedBody SmplBody::posed(const ShapedBody& body, const Pose& pose) const {
  const int joint_count = skeleton().joint_count();
  if (pose.joint_count() != joint_count) throw InvalidInputError(fmt::format("pose: {} rotations for {} joints", pose.joint_count(), joint_count));
  Eigen::VectorXf features((joint_count - 1) * 9);
  for (int j = 1; j < joint_count; ++j) {
    const Eigen::Matrix3f delta = pose.rotations[j] - Eigen::Matrix3f::Identity();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) features[(j - 1) * 9 + r * 3 + c] = delta(r, c);  // row-major, as SMPL flattens
    }
  }
  const Eigen::VectorXf offsets = pose_directions_ * features;
  const Vertices corrected = body.vertices + Eigen::Map<const Vertices>(offsets.data(), body.vertices.rows(), 3);
  const Transforms transforms = skinning_transforms(body.joints, skeleton().joint_parents(), pose.rotations);
  // SMPL's own full weights: the ground-truth mesh is the model as its authors define it.
  JointIndices all_joints(corrected.rows(), joint_count);
  for (Eigen::Index i = 0; i < corrected.rows(); ++i) all_joints.row(i) = Eigen::RowVectorXi::LinSpaced(joint_count, 0, joint_count - 1);
  return {skin_vertices(corrected, all_joints, JointWeights(full_weights_), transforms), posed_joints(body.joints, transforms)};
}

}  // namespace skinpose
