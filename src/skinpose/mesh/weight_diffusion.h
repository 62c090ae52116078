#pragma once
/// \file weight_diffusion.h
/// Implicit diffusion of per-vertex values over a mesh, the regulariser Yang et al. apply to
/// predicted skinning weights at inference: W' = (D + λ(D − A))⁻¹ D W, with A the mesh's
/// vertex adjacency and D its degrees (a backward-Euler heat step of the graph Laplacian, in
/// the symmetric form that a sparse Cholesky solves). Weights that jump between neighbours
/// tear the skin under LBS; diffused ones blend smoothly across joints.

#include "skinpose/mesh/mesh.h"
#include "skinpose/mesh/subset_interpolation.h"

namespace skinpose {

/// values [V,C] over the vertices of `triangles` → diffused [V,C]; λ = 0 returns them as
/// they are. Each column keeps its degree-weighted sum (diffusion moves weight, it makes
/// none), so rows that summed to 1 still sum to 1 up to rounding. Isolated vertices keep
/// their values.
VertexValues diffuse_vertex_values(const VertexValues& values, const Triangles& triangles, float lambda);

}  // namespace skinpose
