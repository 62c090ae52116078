#include "skinpose/mesh/layer_weights.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <vector>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "skinpose/mesh/mesh_parts.h"
#include "skinpose/mesh/point_grid.h"
#include "skinpose/mesh/surface_samples.h"
#include "skinpose/util/error.h"

namespace skinpose {

namespace {

/// At most this many surface samples in all: a finer spacing would only cost time.
constexpr double kMaxSamples = 2e5;

}  // namespace

LayeredParts give_layers_the_weights_beneath(const Mesh& mesh, float distance, JointIndices& joints, JointWeights& weights) {
  const Eigen::Index v_count = mesh.vertex_count();
  if (joints.rows() != v_count || weights.rows() != v_count || joints.cols() != weights.cols()) {
    throw InvalidInputError(fmt::format("layer weights: {} vertices, joints {}x{}, weights {}x{}", v_count, joints.rows(), joints.cols(), weights.rows(), weights.cols()));
  }
  const MeshParts parts = mesh_parts(mesh);
  LayeredParts out;
  if (parts.vertices.size() < 2 || !(distance > 0)) return out;
  std::vector<std::size_t> by_area(parts.vertices.size());
  std::iota(by_area.begin(), by_area.end(), 0);
  std::stable_sort(by_area.begin(), by_area.end(), [&](std::size_t a, std::size_t b) { return parts.areas[a] > parts.areas[b]; });
  std::vector<std::size_t> part_of(static_cast<std::size_t>(v_count));
  for (std::size_t p = 0; p < parts.vertices.size(); ++p) {
    for (const Eigen::Index v : parts.vertices[p]) part_of[static_cast<std::size_t>(v)] = p;
  }
  std::vector<std::vector<Eigen::Index>> part_triangles(parts.vertices.size());
  for (Eigen::Index t = 0; t < mesh.triangle_count(); ++t) part_triangles[part_of[static_cast<std::size_t>(mesh.triangles(t, 0))]].push_back(t);
  // Half the reach apart, so a point within it of a surface is within it of a sample there
  // give or take the spacing; the whole surface in at most kMaxSamples.
  const auto spacing = static_cast<float>(std::max(0.5 * distance, std::sqrt(2.0 * parts.total_area / kMaxSamples)));

  SurfaceSamples larger;  // the surface of every part bigger than the one at hand
  // A grid over larger's first `built` samples, rebuilt when those after it (searched one by
  // one) pass a twentieth of them: a mesh of thousands of small parts then costs a few
  // hundred grids, not one a part.
  Vertices beneath;
  std::unique_ptr<PointGrid> grid;
  std::size_t built = 0;
  const auto nearest_larger = [&](const Eigen::RowVector3f& p, float within) {
    PointGrid::Nearest best = grid ? grid->nearest(p, within) : PointGrid::Nearest{-1, std::numeric_limits<float>::infinity()};
    for (std::size_t k = built; k < larger.points.size(); ++k) {
      const float d = (larger.points[k] - p).squaredNorm();
      if (d < best.squared && d <= within * within) best = {static_cast<Eigen::Index>(k), d};
    }
    return best;
  };
  for (std::size_t rank = 0; rank < by_area.size(); ++rank) {
    const std::size_t p = by_area[rank];
    const std::vector<Eigen::Index>& part = parts.vertices[p];
    SurfaceSamples own;
    for (const Eigen::Index t : part_triangles[p]) own.add_triangle(mesh, t, spacing);
    if (rank > 0 && part.size() >= 3 && !larger.points.empty() && !own.points.empty()) {
      if (20 * (larger.points.size() - built) > std::max<std::size_t>(built, 20 * 256)) {
        beneath = larger.matrix();
        grid = std::make_unique<PointGrid>(beneath);
        built = larger.points.size();
      }
      // A layer lies on the larger parts over at least half its area: a box figure's arm
      // touches its trunk with one side of six and is no layer, a shell over it is.
      double close = 0, total = 0;
      for (std::size_t k = 0; k < own.points.size(); ++k) {
        total += own.areas[k];
        if (nearest_larger(own.points[k], distance).index >= 0) close += own.areas[k];
      }
      if (total > 0 && 2 * close >= total) {
        for (const Eigen::Index v : part) {
          const Eigen::Index under = larger.corners[static_cast<std::size_t>(nearest_larger(mesh.vertices.row(v), std::numeric_limits<float>::infinity()).index)];
          joints.row(v) = joints.row(under);
          weights.row(v) = weights.row(under);
        }
        ++out.parts;
        out.vertices += static_cast<int>(part.size());
      }
    }
    larger.append(own);
  }
  return out;
}

}  // namespace skinpose
