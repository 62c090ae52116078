#include "skinpose/infer/unposed_fallback.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "skinpose/mesh/geometry.h"

namespace skinpose {

namespace {

/// Every `stride`-th row, centred on the bounding box of all rows.
Eigen::Matrix<float, Eigen::Dynamic, 3> centred_sample(const Vertices& vertices, int max_points) {
  const Eigen::Index n = vertices.rows(), stride = std::max<Eigen::Index>(1, (n + max_points - 1) / max_points);
  const Eigen::Vector3f centre = bounding_box(vertices).center();
  Eigen::Matrix<float, Eigen::Dynamic, 3> out((n + stride - 1) / stride, 3);
  for (Eigen::Index i = 0, row = 0; i < n; i += stride, ++row) out.row(row) = vertices.row(i) - centre.transpose();
  return out;
}

double mean_nearest(const Eigen::Matrix<float, Eigen::Dynamic, 3>& from, const Eigen::Matrix<float, Eigen::Dynamic, 3>& to) {
  double sum = 0;
  for (Eigen::Index i = 0; i < from.rows(); ++i) {
    float best = std::numeric_limits<float>::max();
    for (Eigen::Index j = 0; j < to.rows(); ++j) best = std::min(best, (from.row(i) - to.row(j)).squaredNorm());
    sum += std::sqrt(static_cast<double>(best));
  }
  return sum / static_cast<double>(from.rows());
}

}  // namespace

double centred_surface_distance(const Vertices& a, const Vertices& b, int max_points) {
  if (a.rows() == 0 || b.rows() == 0) return 0.0;
  const auto sa = centred_sample(a, max_points), sb = centred_sample(b, max_points);
  return 0.5 * (mean_nearest(sa, sb) + mean_nearest(sb, sa));
}

bool worse_than_unposed(const Vertices& posed, const Vertices& unposed, const Vertices& reference) {
  return centred_surface_distance(posed, reference) > centred_surface_distance(unposed, reference);
}

}  // namespace skinpose
