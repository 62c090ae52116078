#include "skinpose/nn/gather_max.h"

#include <algorithm>

#include <ATen/ATen.h>
#include <ATen/Parallel.h>
#include <torch/autograd.h>

#include "skinpose/nn/edge_conv.h"

namespace skinpose {

namespace {

class GatherMax : public torch::autograd::Function<GatherMax> {
 public:
  static at::Tensor forward(torch::autograd::AutogradContext* context, const at::Tensor& values, const at::Tensor& neighbors) {
    const at::Tensor source = values.contiguous();
    const at::Tensor index = neighbors.contiguous();
    const int64_t batch = source.size(0), count = source.size(1), channels = source.size(2);
    const int64_t points = index.size(1), k = index.size(2);
    at::Tensor out = at::empty({batch, points, channels}, source.options());
    const float* in = source.data_ptr<float>();
    const int64_t* idx = index.data_ptr<int64_t>();
    float* result = out.data_ptr<float>();
    // Only floats in the hot loop, so it compiles to packed max instructions; the winners
    // are found again in backward.
    at::parallel_for(0, batch * points, 64, [&](int64_t begin, int64_t end) {
      for (int64_t row = begin; row < end; ++row) {
        const float* base = in + (row / points) * count * channels;
        float* best = result + row * channels;
        const int64_t* row_index = idx + row * k;
        const float* first = base + row_index[0] * channels;
        for (int64_t c = 0; c < channels; ++c) best[c] = first[c];
        for (int64_t n = 1; n < k; ++n) {
          const float* candidate = base + row_index[n] * channels;
          for (int64_t c = 0; c < channels; ++c) best[c] = std::max(best[c], candidate[c]);
        }
      }
    });
    context->save_for_backward({source, index, out});
    return out;
  }

  static torch::autograd::variable_list backward(torch::autograd::AutogradContext* context, torch::autograd::variable_list grad_outputs) {
    const auto saved = context->get_saved_variables();
    const at::Tensor& source = saved[0];
    const at::Tensor& index = saved[1];
    const at::Tensor& out = saved[2];
    const at::Tensor grad = grad_outputs[0].contiguous();
    const int64_t batch = source.size(0), count = source.size(1), channels = source.size(2);
    const int64_t points = index.size(1), k = index.size(2);
    at::Tensor grad_values = at::zeros_like(source);
    const float* in = source.data_ptr<float>();
    const int64_t* idx = index.data_ptr<int64_t>();
    const float* best = out.data_ptr<float>();
    const float* upstream = grad.data_ptr<float>();
    float* downstream = grad_values.data_ptr<float>();
    // Each output's gradient goes to the first neighbour that attains the max (as
    // torch.max does). Samples touch disjoint rows, so they run in parallel.
    at::parallel_for(0, batch, 1, [&](int64_t begin, int64_t end) {
      for (int64_t b = begin; b < end; ++b) {
        const float* base = in + b * count * channels;
        float* target = downstream + b * count * channels;
        for (int64_t p = 0; p < points; ++p) {
          const int64_t row = b * points + p;
          for (int64_t c = 0; c < channels; ++c) {
            const float winner = best[row * channels + c];
            for (int64_t n = 0; n < k; ++n) {
              const int64_t j = idx[row * k + n];
              if (base[j * channels + c] == winner) {
                target[j * channels + c] += upstream[row * channels + c];
                break;
              }
            }
          }
        }
      }
    });
    return {grad_values, at::Tensor()};
  }
};

}  // namespace

at::Tensor gather_max(const at::Tensor& values, const at::Tensor& neighbors) {
  TORCH_CHECK(values.dim() == 3 && neighbors.dim() == 3 && values.size(0) == neighbors.size(0), "gather_max: values ", values.sizes(),
              " neighbors ", neighbors.sizes());
  if (!values.device().is_cpu() || values.scalar_type() != at::kFloat) return std::get<0>(gather_neighbors(values, neighbors).max(2));
  return GatherMax::apply(values, neighbors);
}

}  // namespace skinpose
