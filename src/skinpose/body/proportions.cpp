#include "skinpose/body/proportions.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "skinpose/body/quadruped_skeleton.h"
#include "skinpose/util/error.h"

namespace skinpose {
namespace {

std::vector<ScaledPart> human_parts() {
  return {
      {{"left_hip", "right_hip", "left_knee", "right_knee"}, -1.0f, 1.0f, true, /*limb=*/true},
      {{"left_ankle", "right_ankle", "left_foot", "right_foot"}},
      {{"pelvis", "spine1", "spine2", "spine3"}},
      {{"neck"}},
      {{"left_collar", "right_collar"}},
      {{"left_shoulder", "right_shoulder", "left_elbow", "right_elbow"}, -1.0f, 1.0f, true, /*limb=*/true},
      {{"left_wrist", "right_wrist", "left_hand", "right_hand"}},
      {{"head"}, -0.5f, 2.0f, /*jittered=*/false},
  };
}

std::vector<ScaledPart> quadruped_parts() {
  std::vector<ScaledPart> parts = {
      {{"pelvis", "spine1", "spine2", "spine3", "spine4"}, -0.5f, 0.5f},
      {{"neck1", "neck2"}, -1.0f, 1.0f, true, /*limb=*/true},
      {{"head", "jaw"}},
      {{"left_ear", "right_ear"}},
      {{}, -1.0f, 1.0f, true, /*limb=*/true}, {{}, -1.0f, 1.0f, true, /*limb=*/true}, {{}},  // the front legs, the hind legs, the feet
      {{"tail1", "tail2", "tail3", "tail4", "tail5"}, -2.0f, 1.0f, true, /*limb=*/true},
  };
  for (const char* side : {"left", "right"}) {
    for (const char* segment : {"leg1", "leg2", "leg3"}) {
      parts[4].joints.push_back(fmt::format("{}_front_{}", side, segment));
      parts[5].joints.push_back(fmt::format("{}_back_{}", side, segment));
    }
    for (const char* end : {"front", "back"}) parts[6].joints.push_back(fmt::format("{}_{}_foot", side, end));
  }
  return parts;
}

/// max^exponent, negative powers as 1 / max^−exponent: the bounds the human draws always had
/// (std::pow(max, −0.5) and 1 / √max can differ in the last bit).
double power(double max, float exponent) { return exponent < 0 ? 1.0 / std::pow(max, -static_cast<double>(exponent)) : std::pow(max, static_cast<double>(exponent)); }

double log_uniform(Random& random, double low, double high) { return std::exp(random.uniform(std::log(low), std::log(high))); }

}  // namespace

const std::vector<ScaledPart>& scaled_parts(const Skeleton& skeleton) {
  static const std::vector<ScaledPart> human = human_parts(), quadruped = quadruped_parts(), none;
  if (skeleton == human_skeleton()) return human;
  if (skeleton == quadruped_skeleton()) return quadruped;
  return none;
}

Proportions sample_proportions(Random& random, const Skeleton& skeleton, float max_scale, float max_thickness) {
  Proportions out = Proportions::natural(skeleton.joint_count());
  const double max = std::max(1.0f, max_scale);
  for (const ScaledPart& part : scaled_parts(skeleton)) {
    const double scale = log_uniform(random, power(max, part.lowest), power(max, part.highest));
    for (const std::string& joint : part.joints) {
      out.scales[skeleton.index(joint)] = static_cast<float>(part.jittered ? scale * log_uniform(random, 1.0 / 1.05, 1.05) : scale);
    }
  }
  // Drawn after every scale, so that the scales are the ones drawn without thickness.
  if (max_thickness <= 1.0f || scaled_parts(skeleton).empty()) return out;
  out.thickness.assign(out.scales.size(), 1.0f);
  for (const ScaledPart& part : scaled_parts(skeleton)) {
    if (!part.limb) continue;
    const float thickness = static_cast<float>(log_uniform(random, power(max_thickness, -0.5f), max_thickness));
    for (const std::string& joint : part.joints) out.thickness[skeleton.index(joint)] = thickness;
  }
  return out;
}

JointPositions bone_axes(const JointPositions& joints, const std::vector<int>& parents) {
  std::vector<int> children(parents.size(), 0), child(parents.size(), -1);
  for (std::size_t j = 0; j < parents.size(); ++j) {
    if (parents[j] < 0) continue;
    ++children[parents[j]];
    child[parents[j]] = static_cast<int>(j);
  }
  JointPositions axes = JointPositions::Zero(joints.rows(), 3);
  for (std::size_t j = 0; j < parents.size(); ++j) {
    Eigen::RowVector3f axis = Eigen::RowVector3f::Zero();
    if (children[j] == 1) axis = joints.row(child[j]) - joints.row(j);
    if (children[j] == 0 && parents[j] >= 0) axis = joints.row(j) - joints.row(parents[j]);
    if (axis.norm() > 1e-8f) axes.row(j) = axis.normalized();
  }
  return axes;
}

ShapedBody restyled(const ShapedBody& body, const Proportions& proportions, const std::vector<int>& parents, const JointIndices& vertex_joints,
                    const JointWeights& vertex_weights) {
  const auto& s = proportions.scales;
  const auto& t = proportions.thickness;
  if (s.size() != parents.size() || static_cast<Eigen::Index>(parents.size()) != body.joints.rows() || (!t.empty() && t.size() != s.size())) {
    throw InvalidInputError(fmt::format("restyled: {} scales, {} thicknesses, {} parents, {} joints", s.size(), t.size(), parents.size(), body.joints.rows()));
  }
  // Each joint's linear map, s_j (t_j I + (1 − t_j) a_j a_jᵀ): its region scaled, and
  // thickened across its bone.
  const JointPositions axes = bone_axes(body.joints, parents);
  std::vector<Eigen::Matrix3f> maps(s.size());
  for (std::size_t j = 0; j < s.size(); ++j) {
    const float thickness = t.empty() ? 1.0f : t[j];
    const Eigen::Vector3f a = axes.row(static_cast<Eigen::Index>(j)).transpose();
    maps[j] = s[j] * (thickness * Eigen::Matrix3f::Identity() + (1.0f - thickness) * a * a.transpose());
  }
  JointPositions joints = body.joints;
  for (std::size_t j = 1; j < parents.size(); ++j) {  // parents precede their children
    const int p = parents[j];
    joints.row(j) = joints.row(p) + s[p] * (body.joints.row(j) - body.joints.row(p));
  }
  const auto moved = [&](Eigen::Index v, const Eigen::RowVector3f& x) {
    Eigen::RowVector3f out = Eigen::RowVector3f::Zero();
    for (Eigen::Index k = 0; k < vertex_joints.cols(); ++k) {
      const int j = vertex_joints(v, k);
      out += vertex_weights(v, k) * (joints.row(j) + (x - body.joints.row(j)) * maps[j].transpose());
    }
    return out;
  };
  ShapedBody out;
  out.joints = joints;
  out.vertices.resize(body.vertices.rows(), 3);
  for (Eigen::Index v = 0; v < body.vertices.rows(); ++v) out.vertices.row(v) = moved(v, body.vertices.row(v));
  out.bone_heads.resize(body.bone_heads.rows(), 3);
  for (Eigen::Index b = 0; b < body.bone_heads.rows(); ++b) {
    Eigen::Index nearest = 0;
    (body.vertices.rowwise() - body.bone_heads.row(b)).rowwise().squaredNorm().minCoeff(&nearest);
    out.bone_heads.row(b) = moved(nearest, body.bone_heads.row(b));
  }
  return out;
}

}  // namespace skinpose
