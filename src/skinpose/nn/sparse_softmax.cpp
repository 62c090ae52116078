#include "skinpose/nn/sparse_softmax.h"

#include <ATen/ATen.h>

namespace skinpose {

at::Tensor sparse_softmax(const at::Tensor& confidences, int k, double epsilon) {
  TORCH_CHECK(k >= 1 && k <= confidences.size(-1), "sparse_softmax: k = ", k, " for ", confidences.size(-1), " joints");
  const auto [top_values, top_indices] = confidences.topk(k, /*dim=*/-1);
  // eq. (6): σ = 1 for the K largest. A gather/scatter keeps the gradient on those K only.
  const at::Tensor shifted = top_values - std::get<0>(top_values.max(-1, /*keepdim=*/true)).detach();
  const at::Tensor exponentials = shifted.exp();
  const at::Tensor normalised = exponentials / (exponentials.sum(-1, /*keepdim=*/true) + epsilon);  // eq. (5)
  return at::zeros_like(confidences).scatter(-1, top_indices, normalised);
}

}  // namespace skinpose
