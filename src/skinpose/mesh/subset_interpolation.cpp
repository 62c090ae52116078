#include "skinpose/mesh/subset_interpolation.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>

#include <fmt/format.h>

#include "skinpose/mesh/point_grid.h"
#include "skinpose/util/error.h"

namespace skinpose {

SubsetInterpolator::SubsetInterpolator(const Mesh& mesh, std::vector<std::int32_t> known, int smoothing_sweeps)
    : known_(std::move(known)), rings_(vertex_rings(mesh.vertex_count(), mesh.triangles)), sweeps_(smoothing_sweeps) {
  const int n = mesh.vertex_count();
  if (known_.empty()) throw InvalidInputError("subset interpolation: no known vertices");
  nearest_.assign(static_cast<std::size_t>(n), -1);
  is_known_.assign(static_cast<std::size_t>(n), 0);
  std::vector<float> distance(static_cast<std::size_t>(n), std::numeric_limits<float>::infinity());
  using Item = std::pair<float, std::int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (std::size_t row = 0; row < known_.size(); ++row) {
    const std::int32_t v = known_[row];
    if (v < 0 || v >= n) throw InvalidInputError(fmt::format("subset interpolation: vertex {} out of range", v));
    is_known_[static_cast<std::size_t>(v)] = 1;
    nearest_[static_cast<std::size_t>(v)] = static_cast<std::int32_t>(row);
    distance[static_cast<std::size_t>(v)] = 0.0f;
    queue.emplace(0.0f, v);
  }
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > distance[static_cast<std::size_t>(v)]) continue;
    for (std::int32_t i = rings_.offsets[static_cast<std::size_t>(v)]; i < rings_.offsets[static_cast<std::size_t>(v) + 1]; ++i) {
      const std::int32_t u = rings_.neighbors[static_cast<std::size_t>(i)];
      const float through = d + (mesh.vertices.row(u) - mesh.vertices.row(v)).norm();
      if (through < distance[static_cast<std::size_t>(u)]) {
        distance[static_cast<std::size_t>(u)] = through;
        nearest_[static_cast<std::size_t>(u)] = nearest_[static_cast<std::size_t>(v)];
        queue.emplace(through, u);
      }
    }
  }
  // Vertices no edge path reaches (other components, hidden parts, a point cloud): their
  // nearest known vertex in space.
  if (std::find(nearest_.begin(), nearest_.end(), -1) == nearest_.end()) return;
  Vertices known_points(static_cast<Eigen::Index>(known_.size()), 3);
  for (std::size_t row = 0; row < known_.size(); ++row) known_points.row(static_cast<Eigen::Index>(row)) = mesh.vertices.row(known_[row]);
  const PointGrid grid(known_points);
  for (int v = 0; v < n; ++v) {
    if (nearest_[static_cast<std::size_t>(v)] < 0) nearest_[static_cast<std::size_t>(v)] = static_cast<std::int32_t>(grid.nearest(mesh.vertices.row(v)).index);
  }
}

VertexValues SubsetInterpolator::interpolate(const VertexValues& values) const {
  if (values.rows() != static_cast<Eigen::Index>(known_.size())) {
    throw InvalidInputError(fmt::format("subset interpolation: {} value rows for {} known vertices", values.rows(), known_.size()));
  }
  const auto n = static_cast<Eigen::Index>(nearest_.size());
  VertexValues out(n, values.cols());
  for (Eigen::Index v = 0; v < n; ++v) out.row(v) = values.row(nearest_[static_cast<std::size_t>(v)]);
  Eigen::RowVectorXf sum(values.cols());
  for (int sweep = 0; sweep < sweeps_; ++sweep) {
    for (Eigen::Index v = 0; v < n; ++v) {
      const auto begin = rings_.offsets[static_cast<std::size_t>(v)], end = rings_.offsets[static_cast<std::size_t>(v) + 1];
      if (is_known_[static_cast<std::size_t>(v)] || begin == end) continue;
      sum.setZero();
      for (auto i = begin; i < end; ++i) sum += out.row(rings_.neighbors[static_cast<std::size_t>(i)]);
      out.row(v) = sum / static_cast<float>(end - begin);
    }
  }
  return out;
}

}  // namespace skinpose
