#include "skinpose/nn/skinning_pool.h"

#include <ATen/ATen.h>

namespace skinpose {

at::Tensor skinning_pool(const at::Tensor& weights, const at::Tensor& features) {
  TORCH_CHECK(weights.dim() == 3 && features.dim() == 3 && weights.size(1) == features.size(1),
              "skinning_pool: weights ", weights.sizes(), " and features ", features.sizes());
  const at::Tensor mass = weights.sum(1).clamp_min(1e-8).unsqueeze(-1);  // [B,J,1]
  return at::bmm(weights.transpose(1, 2), features) / mass;              // eq. (10)
}

at::Tensor skinning_unpool(const at::Tensor& weights, const at::Tensor& joint_features) {
  TORCH_CHECK(weights.size(2) == joint_features.size(1), "skinning_unpool: weights ", weights.sizes(), " and joints ", joint_features.sizes());
  return at::bmm(weights, joint_features);  // eq. (13)
}

}  // namespace skinpose
