#pragma once
/// \file mesh_topology.h
/// A mesh's static neighbourhoods as tensors for the networks, computed once per mesh.

#include <ATen/Tensor.h>

#include "skinpose/forward/feature_matrix.h"
#include "skinpose/mesh/mesh.h"
#include "skinpose/mesh/subset_interpolation.h"

namespace skinpose {

/// forward/network_input.h's padded_rings as a tensor [V,R] int64.
at::Tensor ring_neighbors(const Vertices& vertices, const Triangles& triangles, int fallback_k = 8);

/// Neighbour lists [N,K] → int64 tensor [N,K] (a copy).
at::Tensor neighbour_tensor(const NeighbourLists& lists);

/// Unique edges [E,2] int64 (for the edge-length loss).
at::Tensor edge_tensor(const Triangles& triangles);

/// vertices [V,3] → float32 tensor [V,3] (a copy).
at::Tensor vertex_tensor(const Vertices& vertices);

/// The other way: a 2-D tensor [N,C] (any device or float type) → a row-major float matrix.
VertexValues tensor_values(const at::Tensor& tensor);

/// Rings of several meshes stacked to [B,V,R_max], each padded to the widest.
at::Tensor stack_rings(const std::vector<at::Tensor>& rings);
/// Two batches of rings [B1,V,R1], [B2,V,R2] joined to [B1+B2,V,max(R1,R2)].
at::Tensor concat_rings(const at::Tensor& first, const at::Tensor& second);

}  // namespace skinpose
