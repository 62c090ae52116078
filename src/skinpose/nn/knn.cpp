#include "skinpose/nn/knn.h"

#include <ATen/ATen.h>
#include <c10/core/GradMode.h>

namespace skinpose {

at::Tensor knn_indices(const at::Tensor& features, int k) {
  TORCH_CHECK(features.dim() == 3, "knn_indices: expected [B,V,C], got ", features.sizes());
  const c10::NoGradGuard no_grad;
  const int64_t batch = features.size(0), count = features.size(1);
  const int64_t neighbours = std::min<int64_t>(k, count);
  at::Tensor result = at::empty({batch, count, neighbours}, features.options().dtype(at::kLong));
  // Row blocks keep the distance matrix small (1024 × V) and its memory reused; a
  // contiguous transpose lets mm take the BLAS path (a strided one is ~10× slower here).
  constexpr int64_t kBlock = 1024;
  for (int64_t b = 0; b < batch; ++b) {
    const at::Tensor points = features[b].contiguous();
    const at::Tensor transposed = points.t().contiguous();
    const at::Tensor squared = points.pow(2).sum(-1).unsqueeze(0);  // [1,V]
    for (int64_t start = 0; start < count; start += kBlock) {
      const int64_t rows = std::min(kBlock, count - start);
      // −‖x_j‖² + 2 x_i·x_j: larger is nearer (‖x_i‖² is constant along the row).
      const at::Tensor closeness = at::addmm(-squared, points.narrow(0, start, rows), transposed, /*beta=*/1.0, /*alpha=*/2.0);
      result[b].narrow(0, start, rows).copy_(std::get<1>(closeness.topk(neighbours, -1)));
    }
  }
  return result;
}

}  // namespace skinpose
