#include "skinpose/mesh/hidden_parts.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <fmt/format.h>

#include "skinpose/mesh/geometry.h"
#include "skinpose/mesh/mesh_parts.h"
#include "skinpose/mesh/topology.h"
#include "skinpose/mesh/weld.h"

namespace skinpose {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// Vertices of a part tested for lying inside another.
constexpr std::size_t kEnclosureProbes = 256;

/// What the enclosure tests may cost a mesh in all, about 0.3 s here: a solid angle of a
/// triangle at a point counts one, and so does each pair of parts looked at. Parts nested a
/// thousand deep, or 50 000 separate cubes, must not hang a transfer (past it, no more parts
/// are found inside others). The armoured player costs about 2 × 10⁴.
constexpr long long kEnclosureBudget = 10'000'000;

struct Part {
  std::vector<Eigen::Index> vertices;
  Triangles triangles;
  BoundingBox box;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< of its vertices
  double volume = 0;                                   ///< of the bounding box
  bool closed = false;
  bool card = false;
};

bool is_flat(const Mesh& mesh, const Part& part) {
  if (part.vertices.size() < 3) return true;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Eigen::Index v : part.vertices) {
    const Eigen::Vector3d d = mesh.vertices.row(v).cast<double>().transpose() - part.centroid;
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

/// Whether `outer` encloses `inner`, charged to `budget` (the pair, then each solid angle);
/// once the budget is spent, no part encloses another.
bool encloses(const Mesh& mesh, const Part& outer, const Part& inner, long long& budget) {
  if (--budget < 0 || !outer.closed || inner.volume >= outer.volume || !box_within(inner.box, outer.box)) return false;
  const std::size_t count = inner.vertices.size(), step = (count + kEnclosureProbes - 1) / kEnclosureProbes;
  for (std::size_t k = 0; k < count; k += step) {
    budget -= outer.triangles.rows();
    if (budget < 0) return false;
    // A hundredth of the way in: a corner on its shell's face has a winding number of ½ by
    // exact arithmetic and either side of it by rounding.
    const Eigen::Vector3d p = mesh.vertices.row(inner.vertices[k]).cast<double>().transpose();
    if (std::abs(winding_number(mesh, outer.triangles, p + 0.01 * (inner.centroid - p))) <= 0.5) return false;
  }
  return true;
}

std::vector<Part> parts_of(const Mesh& mesh) {
  const MeshParts split = mesh_parts(mesh);
  std::vector<std::size_t> part_of(static_cast<std::size_t>(mesh.vertex_count()));
  for (std::size_t p = 0; p < split.vertices.size(); ++p) {
    for (const Eigen::Index v : split.vertices[p]) part_of[static_cast<std::size_t>(v)] = p;
  }
  std::vector<std::vector<Eigen::Index>> faces(split.vertices.size());
  for (Eigen::Index f = 0; f < mesh.triangle_count(); ++f) faces[part_of[static_cast<std::size_t>(mesh.triangles(f, 0))]].push_back(f);
  std::vector<Part> parts;
  for (std::size_t p = 0; p < split.vertices.size(); ++p) {
    if (faces[p].empty()) continue;  // a lone vertex: nothing to see or hide
    Part& part = parts.emplace_back();
    part.vertices = split.vertices[p];
    part.triangles.resize(static_cast<Eigen::Index>(faces[p].size()), 3);
    for (std::size_t k = 0; k < faces[p].size(); ++k) part.triangles.row(static_cast<Eigen::Index>(k)) = mesh.triangles.row(faces[p][k]);
    Vertices points(static_cast<Eigen::Index>(part.vertices.size()), 3);
    for (std::size_t k = 0; k < part.vertices.size(); ++k) points.row(static_cast<Eigen::Index>(k)) = mesh.vertices.row(part.vertices[k]);
    part.box = bounding_box(points);
    part.volume = part.box.extent().cast<double>().prod();
    part.centroid = points.colwise().mean().cast<double>().transpose();
    part.card = is_flat(mesh, part);
    const EdgeIncidence edges = edge_incidence(part.triangles);
    part.closed = !part.card && edges.boundary_edges == 0 && edges.non_manifold_edges == 0;
  }
  return parts;
}

/// The bounding-box diagonal of the parts not `hide`s.
float seen_span(const std::vector<Part>& parts, const std::vector<bool>& hide) {
  Eigen::Vector3f lower = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity()), upper = -lower;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    if (hide[p]) continue;
    lower = lower.cwiseMin(parts[p].box.lower);
    upper = upper.cwiseMax(parts[p].box.upper);
  }
  return (upper.array() >= lower.array()).all() ? (upper - lower).norm() : 0.0f;
}

}  // namespace

std::vector<std::uint8_t> hidden_vertices(const Mesh& mesh, HiddenParts* hidden) {
  if (hidden) *hidden = {};
  std::vector<std::uint8_t> out(static_cast<std::size_t>(mesh.vertex_count()), 0);
  if (mesh.triangle_count() == 0) return out;
  const std::vector<Part> parts = parts_of(mesh);
  HiddenParts counts;
  counts.parts = static_cast<int>(parts.size());
  if (parts.size() < 2) {
    if (hidden) *hidden = counts;
    return out;
  }
  std::vector<bool> card(parts.size()), enclosed(parts.size(), false);
  for (std::size_t p = 0; p < parts.size(); ++p) card[p] = parts[p].card, counts.cards += card[p] ? 1 : 0;
  long long budget = kEnclosureBudget;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    for (std::size_t q = 0; !card[p] && !enclosed[p] && q < parts.size() && budget >= 0; ++q) {
      if (q != p && encloses(mesh, parts[q], parts[p], budget)) enclosed[p] = true, ++counts.enclosed;
    }
  }
  std::vector<bool> hide = card;
  if (counts.enclosed >= kMinEnclosedParts) {
    for (std::size_t p = 0; p < parts.size(); ++p) hide[p] = hide[p] || enclosed[p];
  } else {
    counts.enclosed = 0;
  }
  const Eigen::Vector3f extent = bounding_box(mesh.vertices).extent();
  if (seen_span(parts, hide) < kMinSeenSpan * extent.norm()) {
    if (hidden) *hidden = {counts.parts, 0, 0};
    return out;
  }
  for (std::size_t p = 0; p < parts.size(); ++p) {
    if (!hide[p]) continue;
    for (const Eigen::Index v : parts[p].vertices) out[static_cast<std::size_t>(v)] = 1;
  }
  if (hidden) *hidden = counts;
  return out;
}

std::string describe_hidden_parts(const Mesh& mesh, const std::string& name) {
  HiddenParts hidden;
  hidden_vertices(weld_vertices(mesh).mesh, &hidden);
  const int count = hidden.cards + hidden.enclosed;
  if (count == 0) return {};
  std::vector<std::string> kinds;
  if (hidden.cards > 0) kinds.push_back(fmt::format("{} card{}", hidden.cards, hidden.cards == 1 ? "" : "s"));
  if (hidden.enclosed > 0) kinds.push_back(fmt::format("{} part{} inside others", hidden.enclosed, hidden.enclosed == 1 ? "" : "s"));
  return fmt::format("{}: the networks see {} of its {} parts; {} follow{} the nearest part they see", name, hidden.parts - count, hidden.parts,
                     fmt::join(kinds, " and "), count == 1 ? "s" : "");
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
