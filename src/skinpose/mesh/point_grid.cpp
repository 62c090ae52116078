#include "skinpose/mesh/point_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "skinpose/mesh/geometry.h"

namespace skinpose {

PointGrid::PointGrid(const Vertices& points) : points_(points) {
  const BoundingBox box = bounding_box(points);
  origin_ = box.lower;
  const float longest = std::max(box.extent().maxCoeff(), 1e-9f);
  cell_ = std::max(longest / std::cbrt(static_cast<float>(points.rows())), longest * 1e-3f);
  for (int a = 0; a < 3; ++a) size_[a] = std::max(1, static_cast<int>(box.extent()[a] / cell_) + 1);
  std::vector<int> count(static_cast<std::size_t>(size_[0]) * size_[1] * size_[2] + 1, 0);
  for (Eigen::Index i = 0; i < points.rows(); ++i) ++count[static_cast<std::size_t>(flat(cell_of(points.row(i)))) + 1];
  std::partial_sum(count.begin(), count.end(), count.begin());
  start_ = count;
  order_.resize(static_cast<std::size_t>(points.rows()));
  for (Eigen::Index i = 0; i < points.rows(); ++i) order_[static_cast<std::size_t>(count[static_cast<std::size_t>(flat(cell_of(points.row(i))))]++)] = static_cast<int>(i);
}

PointGrid::Nearest PointGrid::nearest(const Eigen::RowVector3f& p, float within) const {
  const Eigen::Vector3i c = cell_of(p);
  Nearest best{-1, std::numeric_limits<float>::infinity()};
  const int most = std::max({size_[0], size_[1], size_[2]});
  for (int r = 0; r <= most; ++r) {
    for (int x = c[0] - r; x <= c[0] + r; ++x) {
      for (int y = c[1] - r; y <= c[1] + r; ++y) {
        for (int z = c[2] - r; z <= c[2] + r; ++z) {
          if (std::max({std::abs(x - c[0]), std::abs(y - c[1]), std::abs(z - c[2])}) != r) continue;  // this shell only
          if (x < 0 || y < 0 || z < 0 || x >= size_[0] || y >= size_[1] || z >= size_[2]) continue;
          const int f = flat({x, y, z});
          for (int k = start_[static_cast<std::size_t>(f)]; k < start_[static_cast<std::size_t>(f) + 1]; ++k) {
            const int i = order_[static_cast<std::size_t>(k)];
            const float d = (points_.row(i) - p).squaredNorm();
            if (d < best.squared) best = {i, d};
          }
        }
      }
    }
    // Every point beyond shell r is at least r cells away from p's cell.
    const float reach = static_cast<float>(r) * cell_;
    if (best.squared <= reach * reach || reach > within) break;
  }
  return best.squared <= within * within ? best : Nearest{-1, std::numeric_limits<float>::infinity()};
}

Eigen::Vector3i PointGrid::cell_of(const Eigen::RowVector3f& p) const {
  Eigen::Vector3i c;
  for (int a = 0; a < 3; ++a) c[a] = std::clamp(static_cast<int>((p[a] - origin_[a]) / cell_), 0, size_[a] - 1);
  return c;
}

}  // namespace skinpose
