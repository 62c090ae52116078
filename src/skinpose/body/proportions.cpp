#include "skinpose/body/proportions.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "skinpose/util/error.h"

namespace skinpose {
namespace {

/// Joints that scale together: a part of the body, both sides.
const std::vector<std::vector<int>>& scaled_parts() {
  // SMPL order: 1/2 hips, 4/5 knees, 7/8 ankles, 10/11 feet, 13/14 collars, 16/17 shoulders,
  // 18/19 elbows, 20/21 wrists, 22/23 hands; 0, 3, 6, 9 the trunk; 12 the neck.
  static const std::vector<std::vector<int>> parts = {
      {1, 2, 4, 5}, {7, 8, 10, 11}, {0, 3, 6, 9}, {12}, {13, 14}, {16, 17, 18, 19}, {20, 21, 22, 23},
  };
  return parts;
}

double log_uniform(Random& random, double low, double high) { return std::exp(random.uniform(std::log(low), std::log(high))); }

}  // namespace

Proportions sample_proportions(Random& random, float max_scale) {
  Proportions out = Proportions::natural(human_skeleton().joint_count());
  const double max = std::max(1.0f, max_scale);
  for (const std::vector<int>& part : scaled_parts()) {
    const double scale = log_uniform(random, 1.0 / max, max);
    for (const int j : part) out.scales[j] = static_cast<float>(scale * log_uniform(random, 1.0 / 1.05, 1.05));
  }
  out.scales[human_skeleton().index("head")] = static_cast<float>(log_uniform(random, 1.0 / std::sqrt(max), max * max));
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
