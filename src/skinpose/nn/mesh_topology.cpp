#include "skinpose/nn/mesh_topology.h"

#include <algorithm>

#include <ATen/ATen.h>

#include "skinpose/forward/network_input.h"
#include "skinpose/mesh/topology.h"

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
  return neighbour_tensor(padded_rings(vertices, triangles, fallback_k));
}

at::Tensor neighbour_tensor(const NeighbourLists& lists) {
  return at::from_blob(const_cast<std::int32_t*>(lists.data()), {lists.rows(), lists.cols()}, at::kInt).to(at::kLong);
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
