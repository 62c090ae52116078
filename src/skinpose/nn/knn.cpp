#include "skinpose/nn/knn.h"

#include "skinpose/forward/feature_knn.h"

#include <ATen/ATen.h>
#include <ATen/Parallel.h>
#include <c10/core/GradMode.h>

#include <algorithm>

namespace skinpose {
namespace {

/// Row blocks keep the closeness matrix in cache-sized pieces whose memory is reused.
constexpr int64_t kBlock = 256;

/// −‖x_j‖² + 2 x_i·x_j for rows [start, start+rows) against all points: larger is nearer
/// (‖x_i‖² is constant along a row). A contiguous transpose lets mm take the BLAS path
/// (a strided one is ~10× slower here).
at::Tensor closeness_block(const at::Tensor& points, const at::Tensor& transposed, const at::Tensor& minus_squared, int64_t start, int64_t rows) {
  return at::addmm(minus_squared, points.narrow(0, start, rows), transposed, /*beta=*/1.0, /*alpha=*/2.0);
}

}  // namespace

at::Tensor knn_indices(const at::Tensor& features, int k) {
  TORCH_CHECK(features.dim() == 3, "knn_indices: expected [B,V,C], got ", features.sizes());
  if (!features.device().is_cpu() || features.scalar_type() != at::kFloat) return knn_indices_reference(features, k);  // a GPU's top-k is fast
  const c10::NoGradGuard no_grad;
  const int64_t batch = features.size(0), count = features.size(1);
  const int64_t neighbours = std::min<int64_t>(k, count);
  at::Tensor result = at::empty({batch, count, neighbours}, features.options().dtype(at::kLong));
  for (int64_t b = 0; b < batch; ++b) {
    const at::Tensor points = features[b].contiguous();
    const at::Tensor transposed = points.t().contiguous();
    at::Tensor minus_squared = at::empty({1, count}, points.options());  // [1,V], summed as forward/feature_knn.cpp sums it
    minus_squared_norms(points.data_ptr<float>(), count, points.size(1), minus_squared.data_ptr<float>());
    int64_t* out = result[b].data_ptr<int64_t>();
    // Each task makes its own blocks (single-threaded BLAS, runtime/threads.cpp) and selects in them.
    const int64_t blocks = (count + kBlock - 1) / kBlock;
    at::parallel_for(0, blocks, 1, [&](int64_t first, int64_t last) {
      for (int64_t block = first; block < last; ++block) {
        const int64_t start = block * kBlock, rows = std::min(kBlock, count - start);
        const at::Tensor closeness = closeness_block(points, transposed, minus_squared, start, rows).contiguous();
        largest_per_row(closeness.data_ptr<float>(), rows, count, neighbours, out + start * neighbours);
      }
    });
  }
  return result;
}

at::Tensor knn_indices_reference(const at::Tensor& features, int k) {
  TORCH_CHECK(features.dim() == 3, "knn_indices_reference: expected [B,V,C], got ", features.sizes());
  const c10::NoGradGuard no_grad;
  const int64_t neighbours = std::min<int64_t>(k, features.size(1));
  const at::Tensor squared = features.pow(2).sum(-1);                                              // [B,V]
  const at::Tensor distances = squared.unsqueeze(2) + squared.unsqueeze(1) - 2 * at::bmm(features, features.transpose(1, 2));  // [B,V,V]
  return std::get<1>(distances.topk(neighbours, -1, /*largest=*/false));
}

}  // namespace skinpose
