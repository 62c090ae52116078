#include "skinpose/forward/skinning_layers.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>


namespace skinpose {

FeatureMatrix sparse_softmax(const FeatureMatrix& confidences, int k, float epsilon) {
  const Eigen::Index joints = confidences.cols();
  const auto top = static_cast<std::size_t>(std::clamp<Eigen::Index>(k, 1, joints));
  FeatureMatrix out = FeatureMatrix::Zero(confidences.rows(), joints);
  std::vector<int> order(static_cast<std::size_t>(joints));
  for (Eigen::Index v = 0; v < confidences.rows(); ++v) {
    std::iota(order.begin(), order.end(), 0);
    std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(top), order.end(),
                      [&](int a, int b) { return confidences(v, a) > confidences(v, b) || (confidences(v, a) == confidences(v, b) && a < b); });
    const float largest = confidences(v, order[0]);
    float total = 0.0f;
    for (std::size_t i = 0; i < top; ++i) total += std::exp(confidences(v, order[i]) - largest);  // eq. (6): σ = 1 for the K largest
    for (std::size_t i = 0; i < top; ++i) out(v, order[i]) = std::exp(confidences(v, order[i]) - largest) / (total + epsilon);  // eq. (5)
  }
  return out;
}

FeatureMatrix row_softmax(const FeatureMatrix& confidences) {
  FeatureMatrix out = (confidences.colwise() - confidences.rowwise().maxCoeff()).array().exp().matrix();
  out.array().colwise() /= out.rowwise().sum().array();
  return out;
}

FeatureMatrix skinning_pool(const FeatureMatrix& weights, const FeatureMatrix& features) {
  const Eigen::VectorXf mass = weights.colwise().sum().transpose().cwiseMax(1e-8f);
  FeatureMatrix out = weights.transpose() * features;
  out.array().colwise() /= mass.array();
  return out;
}

FeatureMatrix skinning_unpool(const FeatureMatrix& weights, const FeatureMatrix& joint_features) { return weights * joint_features; }

}  // namespace skinpose
