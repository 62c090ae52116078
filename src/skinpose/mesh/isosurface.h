#pragma once
/// \file isosurface.h
/// The zero level set of a scalar field, by marching tetrahedra on a regular grid. Each grid
/// cube is cut into the six tetrahedra around its main diagonal (Kuhn's triangulation, which
/// neighbouring cubes share face for face), so no sign pattern is ambiguous: the surface of a
/// field that is negative inside and positive on the grid's border is a closed, consistently
/// oriented 2-manifold, which marching cubes' 256-case table does not promise.

#include <functional>

#include <Eigen/Core>

#include "skinpose/mesh/mesh.h"

namespace skinpose {

/// The surface field(x) = 0 inside the box [lower, upper] sampled every `spacing`, triangles
/// wound outward (towards positive values). Values within 1e-7 of zero count as outside, so
/// no crossing falls on a grid point; crossings close to one still make sliver triangles,
/// which simplification (mesh/simplify.h) collapses first. Throws
/// InvalidInputError for a spacing that is not positive or a grid over 512 points a side.
Mesh isosurface(const std::function<float(const Eigen::Vector3f&)>& field, const Eigen::Vector3f& lower, const Eigen::Vector3f& upper,
                float spacing);

}  // namespace skinpose
