#include "skinpose/mesh/surface_samples.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace skinpose {

void SurfaceSamples::add_triangle(const Mesh& mesh, Eigen::Index t, float spacing) {
  const Eigen::Index a = mesh.triangles(t, 0), b = mesh.triangles(t, 1), c = mesh.triangles(t, 2);
  const Eigen::RowVector3f pa = mesh.vertices.row(a), pb = mesh.vertices.row(b), pc = mesh.vertices.row(c);
  const float longest = std::max({(pb - pa).norm(), (pc - pb).norm(), (pa - pc).norm()});
  const int n = std::clamp(static_cast<int>(std::ceil(longest / spacing)), 1, 1000);
  const double area = 0.5 * static_cast<double>((pb - pa).cross(pc - pa).norm());
  const double share = area / (static_cast<double>(n + 1) * (n + 2) / 2);
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; i + j <= n; ++j) {
      const int k = n - i - j;  // the weights of a, b, c are i, j, k over n
      points.push_back((static_cast<float>(i) * pa + static_cast<float>(j) * pb + static_cast<float>(k) * pc) / static_cast<float>(n));
      areas.push_back(share);
      corners.push_back(i >= j && i >= k ? a : j >= k ? b : c);
    }
  }
}

void SurfaceSamples::append(const SurfaceSamples& more) {
  points.insert(points.end(), more.points.begin(), more.points.end());
  areas.insert(areas.end(), more.areas.begin(), more.areas.end());
  corners.insert(corners.end(), more.corners.begin(), more.corners.end());
}

Vertices SurfaceSamples::matrix() const {
  Vertices out(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t k = 0; k < points.size(); ++k) out.row(static_cast<Eigen::Index>(k)) = points[k];
  return out;
}

}  // namespace skinpose
