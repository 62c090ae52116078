#include "skinpose/nn/tensor_fingerprint.h"

namespace skinpose {

std::uint64_t tensor_fingerprint(const std::vector<torch::Tensor>& tensors) {
  std::uint64_t hash = 14695981039346656037ull;
  for (const torch::Tensor& tensor : tensors) {
    const torch::Tensor bytes = tensor.detach().cpu().contiguous();
    const auto* data = static_cast<const unsigned char*>(bytes.data_ptr());
    for (std::size_t i = 0; i < bytes.nbytes(); ++i) {
      hash ^= data[i];
      hash *= 1099511628211ull;
    }
  }
  return hash;
}

std::uint64_t weights_fingerprint(const torch::nn::Module& module) {
  std::vector<torch::Tensor> tensors = module.parameters();
  for (const torch::Tensor& buffer : module.buffers()) tensors.push_back(buffer);
  return tensor_fingerprint(tensors);
}

}  // namespace skinpose
