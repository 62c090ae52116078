#include "skinpose/mesh/triangulate.h"

#include <cstring>

namespace skinpose {

void append_triangle_fan(std::span<const std::int32_t> polygon, std::vector<std::int32_t>& triangles) {
  for (std::size_t i = 1; i + 1 < polygon.size(); ++i) {
    triangles.push_back(polygon[0]);
    triangles.push_back(polygon[i]);
    triangles.push_back(polygon[i + 1]);
  }
}

Triangles to_triangles(const std::vector<std::int32_t>& flat) {
  Triangles triangles(static_cast<Eigen::Index>(flat.size() / 3), 3);
  if (!flat.empty()) std::memcpy(triangles.data(), flat.data(), flat.size() * sizeof(std::int32_t));
  return triangles;
}

}  // namespace skinpose
