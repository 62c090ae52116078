#include "skinpose/nn/skeleton_prior.h"

#include <ATen/ATen.h>
#include <torch/utils.h>

namespace skinpose {

namespace {

/// The cross-product matrices [B,3,3] of vectors [B,3].
at::Tensor skew(const at::Tensor& v) {
  const at::Tensor zero = at::zeros_like(v.select(-1, 0));
  const at::Tensor x = v.select(-1, 0), y = v.select(-1, 1), z = v.select(-1, 2);
  return at::stack({at::stack({zero, -z, y}, -1), at::stack({z, zero, -x}, -1), at::stack({-y, x, zero}, -1)}, -2);
}

/// The smallest rotations [B,3,3] taking unit vectors a to unit vectors b [B,3] (Rodrigues);
/// the identity where `valid` [B] is false.
at::Tensor rotation_between(const at::Tensor& a, const at::Tensor& b, const at::Tensor& valid) {
  const at::Tensor k = skew(at::cross(a, b, -1));
  const at::Tensor c = (a * b).sum(-1).clamp_min(-1.0 + 1e-6);
  const at::Tensor identity = at::eye(3, a.options()).expand({a.size(0), 3, 3});
  const at::Tensor r = identity + k + at::matmul(k, k) / (1.0 + c).view({-1, 1, 1});
  return at::where(valid.view({-1, 1, 1}), r, identity);
}

/// The proper rotations [B,3,3] minimising Σ_c m_c ‖R a_c − b_c‖² (Kabsch).   a, b [B,C,3], m [B,C]
at::Tensor kabsch(const at::Tensor& a, const at::Tensor& b, const at::Tensor& m) {
  const at::Tensor h = at::matmul((b * m.unsqueeze(-1)).transpose(1, 2), a);  // Σ m b aᵀ [B,3,3]
  const auto [u, s, vh] = at::linalg_svd(h);
  const at::Tensor d = at::sign(at::linalg_det(at::matmul(u, vh)));
  const at::Tensor fix = at::stack({at::ones_like(d), at::ones_like(d), d}, -1);
  return at::matmul(u * fix.unsqueeze(1), vh);
}

}  // namespace

at::Tensor bone_aligning_rotations(const at::Tensor& source_joints, const at::Tensor& reference_joints, const std::vector<int>& parents) {
  const auto joints = static_cast<int>(parents.size());
  std::vector<std::vector<int>> children(parents.size());
  for (int j = 1; j < joints; ++j) children[static_cast<std::size_t>(parents[j])].push_back(j);
  const at::Tensor identity = at::eye(3, source_joints.options()).expand({source_joints.size(0), 3, 3});
  std::vector<at::Tensor> rotations(parents.size());
  for (int j = 0; j < joints; ++j) {
    const at::Tensor inherited = parents[j] < 0 ? identity : rotations[static_cast<std::size_t>(parents[j])];
    const std::vector<int>& bones = children[static_cast<std::size_t>(j)];
    if (bones.empty()) {
      rotations[static_cast<std::size_t>(j)] = inherited;
      continue;
    }
    const at::Tensor index = at::tensor(std::vector<std::int64_t>(bones.begin(), bones.end()), at::kLong).to(source_joints.device());
    const at::Tensor source_bones = source_joints.index_select(1, index) - source_joints.select(1, j).unsqueeze(1);      // [B,C,3]
    const at::Tensor reference_bones = reference_joints.index_select(1, index) - reference_joints.select(1, j).unsqueeze(1);
    const at::Tensor a = at::matmul(source_bones, inherited.transpose(1, 2));  // inherited · bone, as rows
    const at::Tensor a_length = a.norm(2, -1), b_length = reference_bones.norm(2, -1);
    const at::Tensor valid = (a_length > 1e-6) & (b_length > 1e-6);  // a zero-length bone has no direction
    const at::Tensor a_unit = a / a_length.clamp_min(1e-6).unsqueeze(-1), b_unit = reference_bones / b_length.clamp_min(1e-6).unsqueeze(-1);
    const at::Tensor turn = bones.size() == 1 ? rotation_between(a_unit.select(1, 0), b_unit.select(1, 0), valid.select(1, 0))
                                              : kabsch(a_unit, b_unit, valid.to(a.scalar_type()));
    rotations[static_cast<std::size_t>(j)] = at::matmul(turn, inherited);
  }
  return at::stack(rotations, 1);
}

at::Tensor skeleton_lbs(const at::Tensor& vertices, const at::Tensor& weights, const at::Tensor& source_joints, const at::Tensor& reference_joints,
                        const std::vector<int>& parents) {
  const torch::NoGradGuard no_grad;
  const at::Tensor rotations = bone_aligning_rotations(source_joints, reference_joints, parents);  // [B,J,3,3]
  // Forward kinematics of the source skeleton: p_c = p_parent + R_parent (s_c − s_parent).
  std::vector<at::Tensor> posed(parents.size());
  for (std::size_t j = 0; j < parents.size(); ++j) {
    const at::Tensor s = source_joints.select(1, static_cast<std::int64_t>(j));
    if (parents[j] < 0) {
      posed[j] = s;
      continue;
    }
    const auto p = static_cast<std::size_t>(parents[j]);
    const at::Tensor bone = s - source_joints.select(1, static_cast<std::int64_t>(p));
    posed[j] = posed[p] + at::matmul(rotations.select(1, static_cast<std::int64_t>(p)), bone.unsqueeze(-1)).squeeze(-1);
  }
  const at::Tensor translations = at::stack(posed, 1) - at::matmul(rotations, source_joints.unsqueeze(-1)).squeeze(-1);  // [B,J,3]
  // v' = (Σ_j w_j R_j) v + Σ_j w_j t_j
  const at::Tensor blended = at::einsum("bvj,bjxy->bvxy", {weights, rotations});
  return at::matmul(blended, vertices.unsqueeze(-1)).squeeze(-1) + at::matmul(weights, translations);
}

}  // namespace skinpose
