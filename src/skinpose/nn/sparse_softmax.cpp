#include "skinpose/nn/sparse_softmax.h"

#include <ATen/ATen.h>

namespace skinpose {

at::Tensor sparse_softmax(const at::Tensor& confidences, int k, double epsilon) {
  TORCH_CHECK(k >= 1 && k <= confidences.size(-1), "sparse_softmax: k = ", k, " for ", confidences.size(-1), " joints");
  return sparse_softmax_at(confidences, std::get<1>(confidences.topk(k, /*dim=*/-1)), epsilon);
}

at::Tensor sparse_softmax_at(const at::Tensor& confidences, const at::Tensor& indices, double epsilon) {
  // eq. (6): σ = 1 at the K indices. A gather/scatter keeps the gradient on those K only.
  const at::Tensor values = confidences.gather(-1, indices);
  const at::Tensor shifted = values - std::get<0>(values.max(-1, /*keepdim=*/true)).detach();
  const at::Tensor exponentials = shifted.exp();
  const at::Tensor normalised = exponentials / (exponentials.sum(-1, /*keepdim=*/true) + epsilon);  // eq. (5)
  return at::zeros_like(confidences).scatter(-1, indices, normalised);
}

}  // namespace skinpose
