#include "skinpose/mesh/simplify.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <meshoptimizer.h>

namespace skinpose {

namespace {

SimplifiedMesh subset(const Mesh& mesh, const std::vector<unsigned>& indices, float error) {
  SimplifiedMesh result;
  result.relative_error = error;
  std::vector<std::int32_t> new_index(static_cast<std::size_t>(mesh.vertex_count()), -1);
  for (const unsigned index : indices) new_index[index] = 0;
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    if (new_index[v] == 0) {
      new_index[v] = static_cast<std::int32_t>(result.kept_vertices.size());
      result.kept_vertices.push_back(v);
    }
  }
  result.mesh.vertices.resize(static_cast<Eigen::Index>(result.kept_vertices.size()), 3);
  for (std::size_t i = 0; i < result.kept_vertices.size(); ++i) {
    result.mesh.vertices.row(static_cast<Eigen::Index>(i)) = mesh.vertices.row(result.kept_vertices[i]);
  }
  result.mesh.triangles.resize(static_cast<Eigen::Index>(indices.size() / 3), 3);
  for (std::size_t i = 0; i < indices.size(); ++i) result.mesh.triangles.data()[i] = new_index[indices[i]];
  return result;
}

}  // namespace

SimplifiedMesh simplify_to_vertex_count(const Mesh& mesh, int target_vertices) {
  const std::vector<unsigned> all(reinterpret_cast<const std::int32_t*>(mesh.triangles.data()),
                                  reinterpret_cast<const std::int32_t*>(mesh.triangles.data()) + mesh.triangles.size());
  auto count_vertices = [&](const std::vector<unsigned>& indices) {
    std::vector<unsigned> sorted = indices;
    std::sort(sorted.begin(), sorted.end());
    return static_cast<int>(std::unique(sorted.begin(), sorted.end()) - sorted.begin());
  };
  if (count_vertices(all) <= target_vertices) return subset(mesh, all, 0.0f);

  // The simplifier targets an index count; search for the one that lands on the vertex count.
  // A closed mesh has about 6 indices per vertex: start there, then correct in proportion
  // to the miss (usually 2–3 runs), staying inside the bracket found so far.
  std::size_t low = 3;
  std::size_t high = all.size();
  std::size_t target_indices = std::clamp<std::size_t>(static_cast<std::size_t>(target_vertices) * 6, low, high);
  std::vector<unsigned> best;
  float best_error = 0.0f;
  int best_distance = -1;
  for (int iteration = 0; iteration < 24 && low <= high; ++iteration) {
    target_indices = target_indices / 3 * 3;
    std::vector<unsigned> indices(all.size());
    float error = 0.0f;
    indices.resize(meshopt_simplify(indices.data(), all.data(), all.size(), mesh.vertices.data(), static_cast<std::size_t>(mesh.vertex_count()),
                                    sizeof(float) * 3, target_indices, /*target_error=*/1.0f, /*options=*/0, &error));
    const int vertices = count_vertices(indices);
    const int distance = std::abs(vertices - target_vertices);
    if (best_distance < 0 || distance < best_distance) {
      best = indices;
      best_error = error;
      best_distance = distance;
    }
    if (distance <= target_vertices / 50) break;
    if (vertices > target_vertices) high = target_indices - 3;
    else low = target_indices + 3;
    if (low > high) break;
    const double scaled = static_cast<double>(target_indices) * target_vertices / std::max(vertices, 1);
    target_indices = static_cast<std::size_t>(scaled);
    if (target_indices <= low || target_indices >= high) target_indices = (low + high) / 2;  // proportion left the bracket: bisect
  }
  return subset(mesh, best, best_error);
}

SimplifiedMesh sample_point_cloud(const Mesh& cloud, int target_points) {
  SimplifiedMesh result;
  const int n = cloud.vertex_count();
  std::vector<char> chosen(static_cast<std::size_t>(n), n <= target_points ? 1 : 0);
  if (n > target_points && n > 0) {
    std::vector<float> distance(static_cast<std::size_t>(n), std::numeric_limits<float>::infinity());
    int next = 0;
    for (int taken = 0; taken < target_points; ++taken) {
      chosen[static_cast<std::size_t>(next)] = 1;
      const Eigen::RowVector3f p = cloud.vertices.row(next);
      int farthest = 0;
      for (int v = 0; v < n; ++v) {
        float& d = distance[static_cast<std::size_t>(v)];
        d = std::min(d, (cloud.vertices.row(v) - p).squaredNorm());
        if (d > distance[static_cast<std::size_t>(farthest)]) farthest = v;
      }
      next = farthest;
    }
  }
  for (int v = 0; v < n; ++v) {
    if (chosen[static_cast<std::size_t>(v)]) result.kept_vertices.push_back(v);
  }
  result.mesh.vertices.resize(static_cast<Eigen::Index>(result.kept_vertices.size()), 3);
  for (std::size_t i = 0; i < result.kept_vertices.size(); ++i) {
    result.mesh.vertices.row(static_cast<Eigen::Index>(i)) = cloud.vertices.row(result.kept_vertices[i]);
  }
  result.mesh.triangles.resize(0, 3);
  return result;
}

}  // namespace skinpose
