#include "skinpose/mesh/subdivide.h"

#include <algorithm>
#include <map>
#include <numeric>

#include "skinpose/util/error.h"

namespace skinpose {

Subdivision subdivide_midpoints(const Mesh& mesh) {
  Subdivision out;
  out.edges = unique_edges(mesh.triangles);
  const auto v = static_cast<std::int32_t>(mesh.vertex_count());
  std::map<std::pair<std::int32_t, std::int32_t>, std::int32_t> midpoint;
  for (Eigen::Index e = 0; e < out.edges.rows(); ++e) midpoint[{out.edges(e, 0), out.edges(e, 1)}] = v + static_cast<std::int32_t>(e);
  auto middle = [&](std::int32_t a, std::int32_t b) { return midpoint.at({std::min(a, b), std::max(a, b)}); };
  out.mesh.vertices = subdivided_vertices(mesh.vertices, out);
  out.mesh.triangles.resize(4 * mesh.triangle_count(), 3);
  for (Eigen::Index f = 0; f < mesh.triangle_count(); ++f) {
    const std::int32_t a = mesh.triangles(f, 0), b = mesh.triangles(f, 1), c = mesh.triangles(f, 2);
    const std::int32_t ab = middle(a, b), bc = middle(b, c), ca = middle(c, a);
    out.mesh.triangles.row(4 * f) << a, ab, ca;
    out.mesh.triangles.row(4 * f + 1) << ab, b, bc;
    out.mesh.triangles.row(4 * f + 2) << ca, bc, c;
    out.mesh.triangles.row(4 * f + 3) << ab, bc, ca;
  }
  return out;
}

Vertices subdivided_vertices(const Vertices& vertices, const Subdivision& subdivision) {
  const Eigen::Index v = vertices.rows(), e = subdivision.edges.rows();
  Vertices out(v + e, 3);
  out.topRows(v) = vertices;
  for (Eigen::Index i = 0; i < e; ++i) out.row(v + i) = 0.5f * (vertices.row(subdivision.edges(i, 0)) + vertices.row(subdivision.edges(i, 1)));
  return out;
}

Rig subdivided_rig(const Rig& rig, const Subdivision& subdivision) {
  const Eigen::Index v = rig.vertex_count(), e = subdivision.edges.rows(), slots = rig.vertex_weights.cols();
  Rig out = rig;
  out.vertex_joints.resize(v + e, slots);
  out.vertex_weights.resize(v + e, slots);
  out.vertex_joints.topRows(v) = rig.vertex_joints;
  out.vertex_weights.topRows(v) = rig.vertex_weights;
  std::vector<float> dense(static_cast<std::size_t>(rig.joint_count()));
  std::vector<int> order(dense.size());
  for (Eigen::Index i = 0; i < e; ++i) {
    std::fill(dense.begin(), dense.end(), 0.0f);
    for (int end = 0; end < 2; ++end) {
      const std::int32_t parent = subdivision.edges(i, end);
      for (Eigen::Index s = 0; s < slots; ++s) dense[static_cast<std::size_t>(rig.vertex_joints(parent, s))] += 0.5f * rig.vertex_weights(parent, s);
    }
    std::iota(order.begin(), order.end(), 0);
    const auto keep = static_cast<std::ptrdiff_t>(std::min<std::size_t>(static_cast<std::size_t>(slots), order.size()));
    std::partial_sort(order.begin(), order.begin() + keep, order.end(), [&](int a, int b) { return dense[a] > dense[b]; });
    float total = 0;
    for (std::ptrdiff_t s = 0; s < keep; ++s) total += dense[static_cast<std::size_t>(order[s])];
    for (Eigen::Index s = 0; s < slots; ++s) {
      const bool used = s < keep && total > 0;
      out.vertex_joints(v + i, s) = used ? order[static_cast<std::size_t>(s)] : 0;
      out.vertex_weights(v + i, s) = used ? dense[static_cast<std::size_t>(order[static_cast<std::size_t>(s)])] / total : 0.0f;
    }
  }
  return out;
}

}  // namespace skinpose
