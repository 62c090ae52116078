#include "skinpose/eval/part_integrity.h"

#include <cmath>

#include <fmt/format.h>

#include "skinpose/mesh/mesh_parts.h"
#include "skinpose/mesh/point_grid.h"
#include "skinpose/mesh/topology.h"
#include "skinpose/mesh/weld.h"
#include "skinpose/util/error.h"

namespace skinpose {

namespace {

/// `length` more than 2× longer or shorter than `other`, and by more than `visible`.
bool stretched(double length, double other, double visible) {
  return (length > 2 * other || other > 2 * length) && std::abs(length - other) > visible;
}

}  // namespace

PartIntegrity part_integrity(const Mesh& source, const Vertices& predicted, const Vertices& truth, double height,
                             const PartIntegrityOptions& options) {
  if (predicted.rows() != source.vertex_count() || truth.rows() != source.vertex_count()) {
    throw InvalidInputError(fmt::format("part integrity: {} source vertices, {} predicted, {} true", source.vertex_count(), predicted.rows(),
                                        truth.rows()));
  }
  const WeldedMesh welded = weld_vertices(source);
  const MeshParts parts = mesh_parts(welded.mesh);
  const auto part_count = parts.vertices.size();
  // Welded vertex → a vertex of the file standing for it (all of its copies move together).
  std::vector<Eigen::Index> original(static_cast<std::size_t>(welded.mesh.vertex_count()));
  for (std::size_t v = welded.original_to_welded.size(); v-- > 0;) original[static_cast<std::size_t>(welded.original_to_welded[v])] = static_cast<Eigen::Index>(v);
  std::vector<int> part_of(original.size());
  for (std::size_t p = 0; p < part_count; ++p) {
    for (const Eigen::Index v : parts.vertices[p]) part_of[static_cast<std::size_t>(v)] = static_cast<int>(p);
  }
  const auto part_of_original = [&](Eigen::Index v) { return static_cast<std::size_t>(part_of[static_cast<std::size_t>(welded.original_to_welded[static_cast<std::size_t>(v)])]); };
  const double visible = options.opening * height;
  const auto length = [](const Vertices& at, Eigen::Index a, Eigen::Index b) { return static_cast<double>((at.row(a) - at.row(b)).norm()); };

  std::vector<char> torn(part_count, 0), apart(part_count, 0);
  const Edges edges = unique_edges(source.triangles);
  int torn_edges = 0;
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    const Eigen::Index a = edges(e, 0), b = edges(e, 1);
    const double result = length(predicted, a, b);
    if (stretched(result, length(source.vertices, a, b), visible) && stretched(result, length(truth, a, b), visible)) {
      torn[part_of_original(a)] = 1;
      ++torn_edges;
    }
  }
  if (part_count > 1) {
    const auto contact = options.contact * height;
    for (std::size_t p = 0; p < part_count; ++p) {
      Vertices points(static_cast<Eigen::Index>(parts.vertices[p].size()), 3);
      for (Eigen::Index i = 0; i < points.rows(); ++i) points.row(i) = truth.row(original[static_cast<std::size_t>(parts.vertices[p][static_cast<std::size_t>(i)])]);
      const PointGrid grid(points);
      for (std::size_t w = 0; w < original.size(); ++w) {
        if (part_of[w] == static_cast<int>(p)) continue;
        const Eigen::Index v = original[w];
        const PointGrid::Nearest near = grid.nearest(truth.row(v));
        const Eigen::Index u = original[static_cast<std::size_t>(parts.vertices[p][static_cast<std::size_t>(near.index)])];
        const double in_truth = std::sqrt(near.squared);
        if (in_truth > contact || length(source.vertices, u, v) > contact) continue;
        if (length(predicted, u, v) - in_truth > visible) apart[p] = apart[static_cast<std::size_t>(part_of[w])] = 1;
      }
    }
  }
  PartIntegrity out;
  out.parts = static_cast<int>(part_count);
  out.torn_edges = torn_edges;
  out.edges = static_cast<int>(edges.rows());
  for (std::size_t p = 0; p < part_count; ++p) {
    out.torn += torn[p];
    out.apart += apart[p];
    out.broken += torn[p] || apart[p] ? 1 : 0;
  }
  return out;
}

}  // namespace skinpose
