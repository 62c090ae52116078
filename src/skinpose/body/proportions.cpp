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
      {{"left_hip", "right_hip", "left_knee", "right_knee"}},
      {{"left_ankle", "right_ankle", "left_foot", "right_foot"}},
      {{"pelvis", "spine1", "spine2", "spine3"}},
      {{"neck"}},
      {{"left_collar", "right_collar"}},
      {{"left_shoulder", "right_shoulder", "left_elbow", "right_elbow"}},
      {{"left_wrist", "right_wrist", "left_hand", "right_hand"}},
      {{"head"}, -0.5f, 2.0f, /*jittered=*/false},
  };
}

std::vector<ScaledPart> quadruped_parts() {
  std::vector<ScaledPart> parts = {
      {{"pelvis", "spine1", "spine2", "spine3", "spine4"}, -0.5f, 0.5f},
      {{"neck1", "neck2"}},
      {{"head", "jaw"}},
      {{"left_ear", "right_ear"}},
      {{}}, {{}}, {{}},  // the front legs, the hind legs, the feet
      {{"tail1", "tail2", "tail3", "tail4", "tail5"}, -2.0f, 1.0f},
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

Proportions sample_proportions(Random& random, const Skeleton& skeleton, float max_scale) {
  Proportions out = Proportions::natural(skeleton.joint_count());
  const double max = std::max(1.0f, max_scale);
  for (const ScaledPart& part : scaled_parts(skeleton)) {
    const double scale = log_uniform(random, power(max, part.lowest), power(max, part.highest));
    for (const std::string& joint : part.joints) {
      out.scales[skeleton.index(joint)] = static_cast<float>(part.jittered ? scale * log_uniform(random, 1.0 / 1.05, 1.05) : scale);
    }
  }
  return out;
}

ShapedBody restyled(const ShapedBody& body, const Proportions& proportions, const std::vector<int>& parents, const JointIndices& vertex_joints,
                    const JointWeights& vertex_weights) {
  const auto& s = proportions.scales;
  if (s.size() != parents.size() || static_cast<Eigen::Index>(parents.size()) != body.joints.rows()) {
    throw InvalidInputError(fmt::format("restyled: {} scales, {} parents, {} joints", s.size(), parents.size(), body.joints.rows()));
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
      out += vertex_weights(v, k) * (joints.row(j) + s[j] * (x - body.joints.row(j)));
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
