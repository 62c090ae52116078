#include "skinpose/body/smpl_body.h"

#include <algorithm>
#include <numeric>

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "skinpose/rig/lbs.h"
#include "skinpose/rig/skeleton.h"
#include "skinpose/mesh/simplify.h"
#include "skinpose/util/error.h"
#include "skinpose/util/npz.h"

namespace skinpose {

namespace {

const NpyArray& require(const std::map<std::string, NpyArray>& arrays, const std::string& name, std::size_t dims,
                        const std::string& source, const char* kind) {
  const auto found = arrays.find(name);
  if (found == arrays.end()) throw InvalidInputError(fmt::format("{}: {} model has no '{}' array", source, kind, name));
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

/// SMAL's joints in SMAL's order (Zuffi et al.'s 33, and the two ears of the 35-joint files),
/// named in our left_/right_ convention.
const std::vector<std::string>& smal_joint_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out = {"pelvis", "pelvis0", "spine", "spine0", "spine1", "spine2", "spine3"};
    const auto leg = [&](const char* side, const char* end) {
      for (const char* segment : {"leg1", "leg2", "leg3", "foot"}) out.push_back(fmt::format("{}_{}_{}", side, end, segment));
    };
    leg("left", "front"), leg("right", "front");
    out.insert(out.end(), {"neck", "head"});
    leg("left", "back"), leg("right", "back");
    for (int t = 1; t <= 7; ++t) out.push_back(fmt::format("tail{}", t));
    out.insert(out.end(), {"mouth", "left_ear", "right_ear"});
    return out;
  }();
  return names;
}

Skeleton smal_skeleton(const NpyArray& kintree, const std::string& source) {
  const auto count = static_cast<std::size_t>(kintree.shape[1]);
  if (count < 17 || count > smal_joint_names().size()) {
    throw InvalidInputError(fmt::format("{}: kintree_table has {} joints; a SMAL model has 17 to {} (33 in Zuffi et al.'s)", source, count, smal_joint_names().size()));
  }
  std::vector<int> parents(count);
  for (std::size_t j = 0; j < count; ++j) parents[j] = j == 0 ? -1 : static_cast<int>(kintree.values[j]);
  return Skeleton("smal", {smal_joint_names().begin(), smal_joint_names().begin() + static_cast<std::ptrdiff_t>(count)}, std::move(parents));
}

/// The rotation from a SMAL file's axes to ours (Y up, head at +Z), read off its rest joints:
/// up from the feet to the spine, forward from the pelvis to the head.
Eigen::Matrix3f smal_frame(const JointPositions& joints, const Skeleton& skeleton) {
  const auto at = [&](const char* name) -> Eigen::Vector3f { return joints.row(skeleton.index(name)).transpose(); };
  const Eigen::Vector3f feet = 0.25f * (at("left_front_foot") + at("right_front_foot") + at("left_back_foot") + at("right_back_foot"));
  const Eigen::Vector3f up = (0.5f * (at("spine") + at("spine3")) - feet).normalized();
  const Eigen::Vector3f ahead = at("head") - at("pelvis");
  const Eigen::Vector3f forward = (ahead - ahead.dot(up) * up).normalized();
  Eigen::Matrix3f rotation;
  rotation.row(0) = up.cross(forward).transpose();  // the character's left
  rotation.row(1) = up.transpose();
  rotation.row(2) = forward.transpose();
  if (!rotation.allFinite()) throw InvalidInputError("SMAL model: its rest joints give no up and forward (feet, spine and head coincide)");
  return rotation;
}

/// Random poses of a SMAL skeleton, by what its joints are called.
std::vector<NamedJointRange> smal_joint_ranges(const Skeleton& skeleton) {
  std::vector<NamedJointRange> ranges;
  for (int j = 1; j < skeleton.joint_count(); ++j) {
    const std::string& name = skeleton.name(j);
    if (name.starts_with("right_")) continue;  // mirrored from the left
    Eigen::Vector3f reach(10, 10, 6);
    if (name.find("leg") != std::string::npos || name.find("foot") != std::string::npos) reach = {30, 5, 8};
    if (name == "neck" || name == "head") reach = {30, 30, 10};
    if (name.starts_with("tail")) reach = {20, 20, 0};
    if (name.ends_with("ear")) reach = {20, 20, 20};
    if (name == "mouth") {
      ranges.push_back({name, {0, 0, 0}, {30, 0, 0}});
      continue;
    }
    ranges.push_back({name, -reach, reach});
  }
  return ranges;
}

}  // namespace

SmplBody::SmplBody(const std::filesystem::path& path, int vertices, float beta_range, SmplLayout layout)
    : path_(path), layout_(layout), beta_range_(beta_range), skeleton_(human_skeleton()) {
  const std::string source = path.string();
  const char* kind = layout == SmplLayout::smpl ? "SMPL" : "SMAL";
  const auto arrays = read_npz(path);
  const NpyArray& v_template = require(arrays, "v_template", 2, source, kind);
  const std::int64_t n = v_template.shape[0];
  require_shape(v_template, "v_template", 1, 3, source);
  const NpyArray& kintree = require(arrays, "kintree_table", 2, source, kind);
  require_shape(kintree, "kintree_table", 0, 2, source);
  if (layout == SmplLayout::smal) skeleton_ = smal_skeleton(kintree, source);
  const int joint_count = skeleton().joint_count();
  require_shape(kintree, "kintree_table", 1, joint_count, source);
  for (int j = 1; j < joint_count; ++j) {
    if (static_cast<int>(kintree.values[j]) != skeleton().parent(j)) {
      throw InvalidInputError(fmt::format("{}: kintree_table gives joint {} parent {}, but the SMPL skeleton has {}", source, j,
                                          kintree.values[j], skeleton().parent(j)));
    }
  }
  const NpyArray& shapedirs = require(arrays, "shapedirs", 3, source, kind);
  require_shape(shapedirs, "shapedirs", 0, n, source);
  require_shape(shapedirs, "shapedirs", 1, 3, source);
  // SMAL files need not carry pose correctives; SMPL's always do.
  const int pose_features = (joint_count - 1) * 9;
  const NpyArray* posedirs = layout == SmplLayout::smal && !arrays.contains("posedirs") ? nullptr : &require(arrays, "posedirs", 3, source, kind);
  if (posedirs != nullptr) {
    require_shape(*posedirs, "posedirs", 0, n, source);
    require_shape(*posedirs, "posedirs", 1, 3, source);
    require_shape(*posedirs, "posedirs", 2, pose_features, source);
  }
  const NpyArray& regressor = require(arrays, "J_regressor", 2, source, kind);
  require_shape(regressor, "J_regressor", 0, joint_count, source);
  require_shape(regressor, "J_regressor", 1, n, source);
  const NpyArray& weights = require(arrays, "weights", 2, source, kind);
  require_shape(weights, "weights", 0, n, source);
  require_shape(weights, "weights", 1, joint_count, source);
  const NpyArray& faces = require(arrays, "f", 2, source, kind);
  require_shape(faces, "f", 1, 3, source);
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
  if (layout == SmplLayout::smal) {
    // Into our axes: the template and every shape direction turn as vectors.
    from_file_ = smal_frame(joint_regressor_ * template_, skeleton_);
    template_ = template_ * from_file_.transpose();
    for (std::int64_t v = 0; v < n; ++v) {
      for (int b = 0; b < beta_count_; ++b) {
        const Eigen::Vector3f direction(shape_directions_(3 * v, b), shape_directions_(3 * v + 1, b), shape_directions_(3 * v + 2, b));
        const Eigen::Vector3f turned = from_file_ * direction;
        for (int c = 0; c < 3; ++c) shape_directions_(3 * v + c, b) = turned[c];
      }
    }
    // Sides by where they are: a file whose "left" legs are on the character's right swaps names.
    const JointPositions rest = joint_regressor_ * template_;
    if (rest(skeleton_.index("left_front_leg1"), 0) < rest(skeleton_.index("right_front_leg1"), 0)) {
      std::vector<std::string> names = skeleton_.joint_names();
      for (int j = 0; j < skeleton_.joint_count(); ++j) names[static_cast<std::size_t>(j)] = skeleton_.name(skeleton_.mirrored(j));
      skeleton_ = Skeleton("smal", std::move(names), skeleton_.joint_parents());
    }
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
  pose_directions_ = Eigen::MatrixXf::Zero(kept * 3, posedirs != nullptr ? pose_features : 0);
  full_weights_.resize(kept, joint_count);
  vertex_joints_ = JointIndices::Zero(kept, 4);
  vertex_weights_ = JointWeights::Zero(kept, 4);
  for (Eigen::Index i = 0; i < kept; ++i) {
    const std::int64_t v = kept_[i];
    for (int p = 0; posedirs != nullptr && p < pose_features; ++p) {
      Eigen::Vector3f offset;
      for (int c = 0; c < 3; ++c) offset[c] = static_cast<float>(posedirs->values[(v * 3 + c) * pose_features + p]);
      pose_directions_.block<3, 1>(3 * i, p) = from_file_ * offset;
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
  if (layout == SmplLayout::smal) smal_poses_.emplace(skeleton_, smal_joint_ranges(skeleton_));
}

std::string SmplBody::description() const {
  return fmt::format("{}:{} ({} of {} vertices, {} betas, {} joints)", layout_ == SmplLayout::smpl ? "smpl" : "smal", path_.string(), kept_.size(),
                     template_.rows(), beta_count_, skeleton_.joint_count());
}

std::optional<Pose> SmplBody::sample_own_pose(Random& random, bool /*held_out*/, std::string* source) const {
  if (layout_ == SmplLayout::smpl) return std::nullopt;  // the generator's human poses
  if (source != nullptr) *source = "random";
  return smal_poses_->sample(random);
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
    // The correctives were learnt in the file's axes.
    const Eigen::Matrix3f delta = from_file_.transpose() * pose.rotations[j] * from_file_ - Eigen::Matrix3f::Identity();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) features[(j - 1) * 9 + r * 3 + c] = delta(r, c);  // row-major, as SMPL flattens
    }
  }
  Vertices corrected = body.vertices;
  if (pose_directions_.cols() > 0) {
    const Eigen::VectorXf offsets = pose_directions_ * features;
    corrected += Eigen::Map<const Vertices>(offsets.data(), body.vertices.rows(), 3);
  }
  const Transforms transforms = skinning_transforms(body.joints, skeleton().joint_parents(), pose.rotations);
  // SMPL's own full weights: the ground-truth mesh is the model as its authors define it.
  JointIndices all_joints(corrected.rows(), joint_count);
  for (Eigen::Index i = 0; i < corrected.rows(); ++i) all_joints.row(i) = Eigen::RowVectorXi::LinSpaced(joint_count, 0, joint_count - 1);
  return {skin_vertices(corrected, all_joints, JointWeights(full_weights_), transforms), posed_joints(body.joints, transforms)};
}

}  // namespace skinpose
