#include "skinpose/mesh/layer_weights.h"

#include <algorithm>
#include <numeric>
#include <vector>

#include <fmt/format.h>

#include "skinpose/mesh/mesh_parts.h"
#include "skinpose/mesh/point_grid.h"
#include "skinpose/util/error.h"

namespace skinpose {

LayeredParts give_layers_the_weights_beneath(const Mesh& mesh, float distance, JointIndices& joints, JointWeights& weights) {
  const Eigen::Index v_count = mesh.vertex_count();
  if (joints.rows() != v_count || weights.rows() != v_count || joints.cols() != weights.cols()) {
    throw InvalidInputError(fmt::format("layer weights: {} vertices, joints {}x{}, weights {}x{}", v_count, joints.rows(), joints.cols(), weights.rows(), weights.cols()));
  }
  const MeshParts parts = mesh_parts(mesh);
  LayeredParts out;
  if (parts.vertices.size() < 2) return out;
  std::vector<std::size_t> by_area(parts.vertices.size());
  std::iota(by_area.begin(), by_area.end(), 0);
  std::stable_sort(by_area.begin(), by_area.end(), [&](std::size_t a, std::size_t b) { return parts.areas[a] > parts.areas[b]; });

  const float reach = distance * distance;
  std::vector<Eigen::Index> larger;  // the vertices of every component bigger than the one at hand
  for (std::size_t rank = 0; rank < by_area.size(); ++rank) {
    const std::vector<Eigen::Index>& part = parts.vertices[by_area[rank]];
    if (rank > 0 && part.size() >= 3 && !larger.empty()) {
      Vertices beneath(static_cast<Eigen::Index>(larger.size()), 3);
      for (std::size_t k = 0; k < larger.size(); ++k) beneath.row(static_cast<Eigen::Index>(k)) = mesh.vertices.row(larger[k]);
      const PointGrid grid(beneath);
      std::vector<PointGrid::Nearest> nearest(part.size());
      std::size_t close = 0;
      for (std::size_t k = 0; k < part.size(); ++k) {
        nearest[k] = grid.nearest(mesh.vertices.row(part[k]));
        if (nearest[k].squared <= reach) ++close;
      }
      if (2 * close >= part.size()) {
        for (std::size_t k = 0; k < part.size(); ++k) {
          const Eigen::Index under = larger[static_cast<std::size_t>(nearest[k].index)];
          joints.row(part[k]) = joints.row(under);
          weights.row(part[k]) = weights.row(under);
        }
        ++out.parts;
        out.vertices += static_cast<int>(part.size());
      }
    }
    larger.insert(larger.end(), part.begin(), part.end());
  }
  return out;
}

}  // namespace skinpose
