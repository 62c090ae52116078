#include "skinpose/mesh/hidden_parts.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include <Eigen/Geometry>
#include <Eigen/Eigenvalues>

#include <fmt/format.h>

#include "skinpose/mesh/canonical_frame.h"
#include "skinpose/mesh/geometry.h"
#include "skinpose/mesh/mesh_parts.h"
#include "skinpose/mesh/topology.h"
#include "skinpose/mesh/weld.h"

namespace skinpose {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// Vertices of a part tested for lying inside another.
constexpr std::size_t kEnclosureProbes = 256;

/// Triangle–point solid angles the enclosure tests may cost a mesh in all, about 0.2 s here:
/// parts nested a thousand deep must not hang a transfer (past it, nothing more is hidden
/// as enclosed). The armoured player costs a few thousand.
constexpr long long kEnclosureBudget = 10'000'000;

struct Part {
  std::vector<Eigen::Index> vertices;
  Triangles triangles;
  BoundingBox box;
  double volume = 0;  ///< of the bounding box
  bool closed = false;
  bool card = false;
};

bool is_flat(const Mesh& mesh, const std::vector<Eigen::Index>& vertices) {
  if (vertices.size() < 3) return true;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Index v : vertices) mean += mesh.vertices.row(v).cast<double>().transpose();
  mean /= static_cast<double>(vertices.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Eigen::Index v : vertices) {
    const Eigen::Vector3d d = mesh.vertices.row(v).cast<double>().transpose() - mean;
    covariance += d * d.transpose();
  }
  const Eigen::Vector3d variance = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvalues();  // ascending
  return std::sqrt(std::max(0.0, variance[0])) <= kCardFlatness * std::sqrt(std::max(0.0, variance[2]));
}

/// The winding number of `triangles` about p (±1 inside a closed surface, 0 outside), by
/// the sum of solid angles (Van Oosterom and Strackee).
double winding_number(const Mesh& mesh, const Triangles& triangles, const Eigen::Vector3d& p) {
  double total = 0;
  for (Eigen::Index f = 0; f < triangles.rows(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(triangles(f, 0)).cast<double>().transpose() - p;
    const Eigen::Vector3d b = mesh.vertices.row(triangles(f, 1)).cast<double>().transpose() - p;
    const Eigen::Vector3d c = mesh.vertices.row(triangles(f, 2)).cast<double>().transpose() - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    total += 2 * std::atan2(a.dot(b.cross(c)), la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la);
  }
  return total / (4 * kPi);
}

bool box_within(const BoundingBox& inner, const BoundingBox& outer) {
  return (inner.lower.array() >= outer.lower.array()).all() && (inner.upper.array() <= outer.upper.array()).all();
}

/// Whether `outer` encloses `inner`, each winding number costing `budget` the outer part's
/// triangles; once the budget is spent, no part encloses another.
bool encloses(const Mesh& mesh, const Part& outer, const Part& inner, long long& budget) {
  if (!outer.closed || inner.volume >= outer.volume || !box_within(inner.box, outer.box)) return false;
  // At most kEnclosureProbes of the inner part's vertices, evenly spread: a body inside a
  // suit would otherwise cost its vertices times the suit's triangles.
  const std::size_t count = inner.vertices.size(), step = std::max<std::size_t>(1, count / kEnclosureProbes);
  for (std::size_t k = 0; k < count; k += step) {
    budget -= outer.triangles.rows();
    if (budget < 0) return false;
    const Eigen::Vector3d p = mesh.vertices.row(inner.vertices[k]).cast<double>().transpose();
    if (std::abs(winding_number(mesh, outer.triangles, p)) <= 0.5) return false;
  }
  return true;
}

}  // namespace

std::vector<std::uint8_t> hidden_vertices(const Mesh& mesh, Hide what, HiddenParts* hidden) {
  if (hidden) *hidden = {};
  const MeshParts mesh_split = mesh_parts(mesh);
  std::vector<std::uint8_t> out(static_cast<std::size_t>(mesh.vertex_count()), 0);
  if (mesh_split.vertices.size() < 2) return out;
  std::vector<std::size_t> part_of(static_cast<std::size_t>(mesh.vertex_count()));
  for (std::size_t p = 0; p < mesh_split.vertices.size(); ++p) {
    for (const Eigen::Index v : mesh_split.vertices[p]) part_of[static_cast<std::size_t>(v)] = p;
  }
  std::vector<std::vector<Eigen::Index>> faces(mesh_split.vertices.size());
  for (Eigen::Index f = 0; f < mesh.triangle_count(); ++f) faces[part_of[static_cast<std::size_t>(mesh.triangles(f, 0))]].push_back(f);
  std::vector<Part> parts(mesh_split.vertices.size());
  for (std::size_t p = 0; p < parts.size(); ++p) {
    Part& part = parts[p];
    part.vertices = mesh_split.vertices[p];
    part.triangles.resize(static_cast<Eigen::Index>(faces[p].size()), 3);
    for (std::size_t k = 0; k < faces[p].size(); ++k) part.triangles.row(static_cast<Eigen::Index>(k)) = mesh.triangles.row(faces[p][k]);
    if (faces[p].empty()) continue;  // a lone vertex: nothing to see or hide
    Vertices points(static_cast<Eigen::Index>(part.vertices.size()), 3);
    for (std::size_t k = 0; k < part.vertices.size(); ++k) points.row(static_cast<Eigen::Index>(k)) = mesh.vertices.row(part.vertices[k]);
    part.box = bounding_box(points);
    part.volume = part.box.extent().cast<double>().prod();
    part.card = is_flat(mesh, part.vertices);
    const EdgeIncidence edges = edge_incidence(part.triangles);
    part.closed = !part.card && edges.boundary_edges == 0 && edges.non_manifold_edges == 0;
  }
  HiddenParts counts;
  for (const Part& part : parts) counts.parts += part.triangles.rows() > 0 ? 1 : 0;
  long long budget = kEnclosureBudget;
  std::vector<bool> hide(parts.size(), false);
  for (std::size_t p = 0; p < parts.size(); ++p) {
    if (parts[p].triangles.rows() == 0) continue;
    if (parts[p].card) {
      hide[p] = true, ++counts.cards;
      continue;
    }
    for (std::size_t q = 0; what == Hide::cards_and_enclosed && q < parts.size() && !hide[p]; ++q) {
      if (q != p && encloses(mesh, parts[q], parts[p], budget)) hide[p] = true, ++counts.enclosed;
    }
  }
  bool any_seen = false;
  for (std::size_t p = 0; p < parts.size(); ++p) any_seen = any_seen || (parts[p].triangles.rows() > 0 && !hide[p]);
  if (!any_seen) {
    if (hidden) hidden->parts = counts.parts;
    return out;
  }
  for (std::size_t p = 0; p < parts.size(); ++p) {
    if (!hide[p]) continue;
    for (const Eigen::Index v : parts[p].vertices) out[static_cast<std::size_t>(v)] = 1;
  }
  if (hidden) *hidden = counts;
  return out;
}

Hide hide_for(const Mesh& mesh) { return is_layered(mesh) ? Hide::cards_and_enclosed : Hide::cards; }

std::string describe_hidden_parts(const Mesh& mesh, const std::string& name) {
  const Mesh welded = weld_vertices(mesh).mesh;
  HiddenParts hidden;
  hidden_vertices(welded, hide_for(welded), &hidden);
  if (hidden.cards + hidden.enclosed == 0) return {};
  std::vector<std::string> kinds;
  if (hidden.cards > 0) kinds.push_back(fmt::format("{} card{}", hidden.cards, hidden.cards == 1 ? "" : "s"));
  if (hidden.enclosed > 0) kinds.push_back(fmt::format("{} part{} inside others", hidden.enclosed, hidden.enclosed == 1 ? "" : "s"));
  return fmt::format("{}: the networks see {} of its {} parts; {} follow the nearest part they see", name, hidden.parts - hidden.cards - hidden.enclosed,
                     hidden.parts, fmt::join(kinds, " and "));
}

SeenTriangles split_seen(const Mesh& mesh, const std::vector<std::uint8_t>& hidden) {
  const Components components = connected_components(mesh.vertex_count(), mesh.triangles);
  std::vector<std::uint8_t> hidden_part(static_cast<std::size_t>(components.count), 0);
  const std::size_t known = std::min(hidden.size(), static_cast<std::size_t>(mesh.vertex_count()));
  for (std::size_t v = 0; v < known; ++v) {
    if (hidden[v]) hidden_part[static_cast<std::size_t>(components.labels[v])] = 1;
  }
  std::vector<Eigen::Index> kept[2];
  for (Eigen::Index f = 0; f < mesh.triangle_count(); ++f) {
    kept[hidden_part[static_cast<std::size_t>(components.labels[static_cast<std::size_t>(mesh.triangles(f, 0))])]].push_back(f);
  }
  SeenTriangles out;
  for (int h = 0; h < 2; ++h) {
    Triangles& triangles = h ? out.hidden : out.seen;
    triangles.resize(static_cast<Eigen::Index>(kept[h].size()), 3);
    for (std::size_t k = 0; k < kept[h].size(); ++k) triangles.row(static_cast<Eigen::Index>(k)) = mesh.triangles.row(kept[h][k]);
  }
  return out;
}

}  // namespace skinpose
