#include "skinpose/mesh/topology.h"

#include <algorithm>
#include <numeric>

namespace skinpose {

namespace {

/// Every directed half-edge as a sorted key (min << 32 | max), one per triangle side.
std::vector<std::uint64_t> sorted_edge_keys(const Triangles& triangles) {
  std::vector<std::uint64_t> keys;
  keys.reserve(static_cast<std::size_t>(triangles.rows()) * 3);
  for (Eigen::Index f = 0; f < triangles.rows(); ++f) {
    for (int c = 0; c < 3; ++c) {
      const auto a = static_cast<std::uint32_t>(triangles(f, c));
      const auto b = static_cast<std::uint32_t>(triangles(f, (c + 1) % 3));
      if (a == b) continue;  // a degenerate triangle's collapsed side is no edge
      keys.push_back((static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b));
    }
  }
  std::sort(keys.begin(), keys.end());
  return keys;
}

int find_root(std::vector<std::int32_t>& parent, int v) {
  while (parent[v] != v) {
    parent[v] = parent[parent[v]];  // path halving
    v = parent[v];
  }
  return v;
}

}  // namespace

Edges unique_edges(const Triangles& triangles) {
  std::vector<std::uint64_t> keys = sorted_edge_keys(triangles);
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  Edges edges(static_cast<Eigen::Index>(keys.size()), 2);
  for (std::size_t e = 0; e < keys.size(); ++e) {
    edges(static_cast<Eigen::Index>(e), 0) = static_cast<std::int32_t>(keys[e] >> 32);
    edges(static_cast<Eigen::Index>(e), 1) = static_cast<std::int32_t>(keys[e] & 0xffffffffu);
  }
  return edges;
}

VertexRings vertex_rings(int vertex_count, const Triangles& triangles) {
  const Edges edges = unique_edges(triangles);
  VertexRings rings;
  rings.offsets.assign(static_cast<std::size_t>(vertex_count) + 1, 0);
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    ++rings.offsets[edges(e, 0) + 1];
    ++rings.offsets[edges(e, 1) + 1];
  }
  std::partial_sum(rings.offsets.begin(), rings.offsets.end(), rings.offsets.begin());
  rings.neighbors.resize(static_cast<std::size_t>(edges.rows()) * 2);
  std::vector<std::int32_t> cursor(rings.offsets.begin(), rings.offsets.end() - 1);
  // Edges are sorted by (i, j), so each ring fills in ascending order: lower neighbours
  // arrive from rows (k, v) before higher ones from rows (v, k).
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    rings.neighbors[cursor[edges(e, 1)]++] = edges(e, 0);
  }
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    rings.neighbors[cursor[edges(e, 0)]++] = edges(e, 1);
  }
  return rings;
}

Components connected_components(int vertex_count, const Triangles& triangles) {
  std::vector<std::int32_t> parent(static_cast<std::size_t>(vertex_count));
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<bool> used(static_cast<std::size_t>(vertex_count), false);
  for (Eigen::Index f = 0; f < triangles.rows(); ++f) {
    for (int c = 0; c < 3; ++c) {
      used[triangles(f, c)] = true;
      const int a = find_root(parent, triangles(f, c));
      const int b = find_root(parent, triangles(f, (c + 1) % 3));
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  }
  Components components;
  components.labels.assign(static_cast<std::size_t>(vertex_count), -1);
  std::vector<std::int32_t> label_of_root(static_cast<std::size_t>(vertex_count), -1);
  for (int v = 0; v < vertex_count; ++v) {
    const int root = find_root(parent, v);
    if (label_of_root[root] < 0) label_of_root[root] = components.count++;
    components.labels[v] = label_of_root[root];
    if (!used[v]) ++components.isolated_vertices;
  }
  return components;
}

EdgeIncidence edge_incidence(const Triangles& triangles) {
  const std::vector<std::uint64_t> keys = sorted_edge_keys(triangles);
  EdgeIncidence incidence;
  for (std::size_t start = 0; start < keys.size();) {
    std::size_t end = start;
    while (end < keys.size() && keys[end] == keys[start]) ++end;
    const std::size_t faces = end - start;
    ++incidence.edge_count;
    if (faces == 1) ++incidence.boundary_edges;
    if (faces >= 3) ++incidence.non_manifold_edges;
    start = end;
  }
  return incidence;
}

long long euler_characteristic(const Triangles& triangles) {
  std::vector<std::int32_t> referenced(triangles.data(), triangles.data() + triangles.size());
  std::sort(referenced.begin(), referenced.end());
  const auto vertices = std::unique(referenced.begin(), referenced.end()) - referenced.begin();
  return static_cast<long long>(vertices) - static_cast<long long>(unique_edges(triangles).rows()) +
         static_cast<long long>(triangles.rows());
}

}  // namespace skinpose
