#include "skinpose/nn/mesh_topology.h"

#include <algorithm>

#include <ATen/ATen.h>

#include "skinpose/mesh/topology.h"
#include "skinpose/nn/knn.h"

namespace skinpose {

at::Tensor vertex_tensor(const Vertices& vertices) {
  return at::from_blob(const_cast<float*>(vertices.data()), {vertices.rows(), 3}, at::kFloat).clone();
}

VertexValues tensor_values(const at::Tensor& tensor) {
  const at::Tensor t = tensor.to(at::kCPU, at::kFloat).contiguous();
  VertexValues values(t.size(0), t.size(1));
  std::copy_n(t.data_ptr<float>(), t.numel(), values.data());
  return values;
}

at::Tensor ring_neighbors(const Vertices& vertices, const Triangles& triangles, int fallback_k) {
  const auto count = static_cast<int>(vertices.rows());
  const VertexRings rings = vertex_rings(count, triangles);
  int width = 1;
  bool needs_fallback = false;
  for (int v = 0; v < count; ++v) {
    width = std::max(width, rings.degree(v));
    needs_fallback = needs_fallback || rings.degree(v) == 0;
  }
  at::Tensor nearest;
  if (needs_fallback) {
    nearest = knn_indices(vertex_tensor(vertices).unsqueeze(0), fallback_k + 1)[0];  // includes the point itself
    width = std::max<int>(width, static_cast<int>(nearest.size(1)) - 1);
  }
  at::Tensor result = at::empty({count, width}, at::kLong);
  auto out = result.accessor<int64_t, 2>();
  for (int v = 0; v < count; ++v) {
    const int degree = rings.degree(v);
    for (int k = 0; k < width; ++k) {
      if (degree > 0) {
        out[v][k] = rings.neighbors[rings.offsets[v] + (k < degree ? k : 0)];
      } else {
        const int64_t available = nearest.size(1) - 1;
        out[v][k] = available > 0 ? nearest[v][1 + std::min<int64_t>(k, available - 1)].item<int64_t>() : v;
      }
    }
  }
  return result;
}

at::Tensor edge_tensor(const Triangles& triangles) {
  const Edges edges = unique_edges(triangles);
  return at::from_blob(const_cast<std::int32_t*>(edges.data()), {edges.rows(), 2}, at::kInt).to(at::kLong);
}

namespace {
/// Widens rings [..., R] to [..., width] by repeating the first neighbour.
at::Tensor widen(const at::Tensor& ring, int64_t width) {
  const int64_t missing = width - ring.size(-1);
  if (missing == 0) return ring;
  std::vector<int64_t> shape(ring.sizes().begin(), ring.sizes().end());
  shape.back() = missing;
  return at::cat({ring, ring.narrow(-1, 0, 1).expand(shape)}, -1);
}
}  // namespace

at::Tensor stack_rings(const std::vector<at::Tensor>& rings) {
  int64_t width = 0;
  for (const auto& ring : rings) width = std::max(width, ring.size(1));
  std::vector<at::Tensor> padded;
  for (const auto& ring : rings) padded.push_back(widen(ring, width));
  return at::stack(padded);
}

at::Tensor concat_rings(const at::Tensor& first, const at::Tensor& second) {
  const int64_t width = std::max(first.size(-1), second.size(-1));
  return at::cat({widen(first, width), widen(second, width)});
}

}  // namespace skinpose
