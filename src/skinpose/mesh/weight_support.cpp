#include "skinpose/mesh/weight_support.h"

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include "skinpose/mesh/topology.h"
#include "skinpose/util/error.h"

namespace skinpose {

namespace {

/// Geodesic (edge-path) distance from the `sources` to every vertex; +∞ where none reaches.
std::vector<float> distances_from(const std::vector<int>& sources, const VertexRings& rings, const Vertices& vertices) {
  std::vector<float> distance(rings.offsets.size() - 1, std::numeric_limits<float>::infinity());
  using Entry = std::pair<float, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  for (const int s : sources) distance[s] = 0.0f, queue.emplace(0.0f, s);
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > distance[v]) continue;
    for (int k = rings.offsets[v]; k < rings.offsets[v + 1]; ++k) {
      const int n = rings.neighbors[k];
      const float through = d + (vertices.row(n) - vertices.row(v)).norm();
      if (through < distance[n]) distance[n] = through, queue.emplace(through, n);
    }
  }
  return distance;
}

}  // namespace

VertexValues restrict_to_surface_support(const VertexValues& weights, const Mesh& mesh, float radius) {
  const int count = static_cast<int>(weights.rows());
  if (count != mesh.vertex_count()) throw InvalidInputError("weight support: the weights are not one row per vertex");
  if (radius <= 0.0f || count == 0) return weights;
  std::vector<std::vector<int>> dominated(static_cast<std::size_t>(weights.cols()));
  for (int v = 0; v < count; ++v) {
    Eigen::Index heaviest = 0;
    weights.row(v).maxCoeff(&heaviest);
    dominated[static_cast<std::size_t>(heaviest)].push_back(v);
  }
  const VertexRings rings = vertex_rings(count, mesh.triangles);
  VertexValues out = weights;
  for (Eigen::Index j = 0; j < weights.cols(); ++j) {
    const std::vector<int>& core = dominated[static_cast<std::size_t>(j)];
    if (core.empty()) continue;
    const std::vector<float> distance = distances_from(core, rings, mesh.vertices);
    for (int v = 0; v < count; ++v) {
      // A piece of the mesh where the joint dominates nowhere (an armour shell, a loose
      // part) has no path to measure: the weight stays as predicted there.
      const float d = distance[v];
      if (d > radius && std::isfinite(d)) out(v, j) *= d >= 2.0f * radius ? 0.0f : 2.0f - d / radius;
    }
  }
  for (int v = 0; v < count; ++v) {
    const float total = out.row(v).sum();
    if (total > 0.0f) out.row(v) /= total;
  }
  return out;
}

}  // namespace skinpose
