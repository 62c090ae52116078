#pragma once
/// \file triangulate.h
/// Polygon faces become triangles on load.

#include <cstdint>
#include <span>
#include <vector>

#include "skinpose/mesh/mesh.h"

namespace skinpose {

/// Appends the fan (p0,p1,p2), (p0,p2,p3), … of a polygon with n >= 3 corners to
/// `triangles` (flat, 3 indices per triangle): n-2 triangles, orientation kept.
void append_triangle_fan(std::span<const std::int32_t> polygon, std::vector<std::int32_t>& triangles);

/// Flat index list (3 per triangle) → Triangles [F,3].
Triangles to_triangles(const std::vector<std::int32_t>& flat);

}  // namespace skinpose
