#include "skinpose/train/losses.h"

#include <ATen/ATen.h>

namespace skinpose {

at::Tensor skinning_weight_loss(const at::Tensor& predicted, const at::Tensor& truth, int k, bool cross_entropy, double epsilon) {
  const double normaliser = static_cast<double>(predicted.size(1)) * static_cast<double>(predicted.size(2));
  if (cross_entropy) return -(truth * (predicted + epsilon).log()).sum({1, 2}).mean() / normaliser;
  const at::Tensor top = std::get<1>(predicted.topk(k, -1));
  const at::Tensor w = predicted.gather(-1, top);
  const at::Tensor w_hat = truth.gather(-1, top);
  // Ŵ = 0 terms vanish; the clamp keeps log finite where a top-k weight underflows to 0.
  const at::Tensor terms = w_hat * (w.clamp_min(epsilon) / (w_hat + epsilon)).log();
  return -terms.sum({1, 2}).mean() / normaliser;  // eq. (17)
}

at::Tensor weight_support_loss(const at::Tensor& confidences, const at::Tensor& truth, double epsilon) {
  const double normaliser = static_cast<double>(confidences.size(1)) * static_cast<double>(confidences.size(2));
  const at::Tensor terms = truth * (confidences.log_softmax(-1) - (truth + epsilon).log());
  return -terms.sum({1, 2}).mean() / normaliser;
}

at::Tensor joint_loss(const at::Tensor& predicted, const at::Tensor& truth) { return (predicted - truth).pow(2).sum(-1).mean(); }

at::Tensor vertex_loss(const at::Tensor& predicted, const at::Tensor& truth) { return (predicted - truth).pow(2).sum(-1).mean(); }

at::Tensor edge_length_loss(const at::Tensor& predicted, const at::Tensor& truth, const at::Tensor& edges) {
  auto lengths = [&](const at::Tensor& vertices) {
    const at::Tensor index_a = edges.select(-1, 0).unsqueeze(-1).expand({-1, -1, 3});
    const at::Tensor index_b = edges.select(-1, 1).unsqueeze(-1).expand({-1, -1, 3});
    return (vertices.gather(1, index_a) - vertices.gather(1, index_b)).norm(2, -1);
  };
  return (lengths(predicted) - lengths(truth)).pow(2).mean();
}

}  // namespace skinpose
