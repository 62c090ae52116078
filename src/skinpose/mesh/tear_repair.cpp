#include "skinpose/mesh/tear_repair.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "skinpose/mesh/topology.h"

namespace skinpose {

namespace {

using Rotations = std::vector<Eigen::Matrix3d>;

/// Per vertex, the worst stretch (≥ 1, either way) of its edges past `onset`; 1 elsewhere.
std::vector<double> stretch_at_vertices(const Mesh& rest, const Edges& edges, const Vertices& posed, const TearRepairOptions& options, TearRepair& report) {
  std::vector<double> worst(static_cast<std::size_t>(rest.vertex_count()), 1.0);
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    const double at_rest = (rest.vertices.row(edges(e, 0)) - rest.vertices.row(edges(e, 1))).norm();
    const double now = (posed.row(edges(e, 0)) - posed.row(edges(e, 1))).norm();
    if (std::abs(now - at_rest) <= options.min_change) continue;
    const double stretch = now > at_rest ? now / at_rest : at_rest / now;  // the longer is over min_change
    if (stretch <= options.onset) continue;
    ++report.stretched_edges;
    report.torn_edges += stretch > options.ratio ? 1 : 0;
    for (const Eigen::Index v : {edges(e, 0), edges(e, 1)}) worst[static_cast<std::size_t>(v)] = std::max(worst[static_cast<std::size_t>(v)], stretch);
  }
  return worst;
}

/// The share of the mend for a piece whose worst edge stretches `stretch`.
float mend_share(double stretch, const TearRepairOptions& options) {
  return static_cast<float>(std::clamp((stretch - options.onset) / (options.ratio - options.onset), 0.0, 1.0));
}

/// The rotation that best carries `v`'s rest 1-ring edges onto its posed ones.
Eigen::Matrix3d ring_rotation(const Vertices& rest, const Vertices& posed, const VertexRings& rings, int v) {
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (int k = rings.offsets[v]; k < rings.offsets[v + 1]; ++k) {
    const int u = rings.neighbors[static_cast<std::size_t>(k)];
    covariance += (rest.row(v) - rest.row(u)).cast<double>().transpose() * (posed.row(v) - posed.row(u)).cast<double>();
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d v_matrix = svd.matrixV();
  if ((v_matrix * svd.matrixU().transpose()).determinant() < 0) v_matrix.col(2) *= -1;  // a turn, not a mirror
  return v_matrix * svd.matrixU().transpose();
}

/// A separate part that the patch covers whole has nothing around it to take a pose from: it
/// takes its rest shape under the rigid motion that best fits its posed vertices (a box of a
/// box figure stays a box), by `share`.
void make_rigid(const Vertices& rest, Vertices& posed, const std::vector<int>& part, float share) {
  const auto count = static_cast<Eigen::Index>(part.size());
  Eigen::Matrix3Xd from(3, count), to(3, count);
  for (Eigen::Index i = 0; i < count; ++i) {
    from.col(i) = rest.row(part[static_cast<std::size_t>(i)]).transpose().cast<double>();
    to.col(i) = posed.row(part[static_cast<std::size_t>(i)]).transpose().cast<double>();
  }
  const Eigen::Matrix4d motion = Eigen::umeyama(from, to, false);
  for (Eigen::Index i = 0; i < count; ++i) {
    const Eigen::Vector3d rigid = motion.topLeftCorner<3, 3>() * from.col(i) + motion.topRightCorner<3, 1>();
    posed.row(part[static_cast<std::size_t>(i)]) += share * (rigid - to.col(i)).transpose().cast<float>();
  }
}

/// The patch's vertices (`unknown[v]` their row, −1 outside) re-solved as-rigid-as-possible
/// with the vertices around them fixed. The first turns come from the 1-rings that no
/// stretched edge touches, carried breadth first over the rest, so a patch whose surroundings
/// turn as one takes its rest shape turned so from the first solve.
void solve_patch(const Vertices& rest, Vertices& posed, const VertexRings& rings, const std::vector<int>& patch, const std::vector<int>& unknown,
                 const std::vector<double>& stretch, int iterations) {
  const auto vertex_count = static_cast<int>(rest.rows());
  const auto n = static_cast<Eigen::Index>(patch.size());
  const auto at = [](const auto& values, int v) { return values[static_cast<std::size_t>(v)]; };
  // The uniform graph Laplacian over the patch; the fixed neighbours go to the right side.
  std::vector<Eigen::Triplet<double>> entries;
  for (Eigen::Index i = 0; i < n; ++i) {
    const int v = patch[static_cast<std::size_t>(i)];
    entries.emplace_back(i, i, rings.degree(v));
    for (int k = rings.offsets[v]; k < rings.offsets[v + 1]; ++k) {
      if (const int j = at(unknown, at(rings.neighbors, k)); j >= 0) entries.emplace_back(i, j, -1.0);
    }
  }
  Eigen::SparseMatrix<double> laplacian(n, n);
  laplacian.setFromTriplets(entries.begin(), entries.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(laplacian);
  if (solver.info() != Eigen::Success) return;

  std::vector<char> turns(static_cast<std::size_t>(vertex_count), 0), known(static_cast<std::size_t>(vertex_count), 0);
  for (const int v : patch) {
    turns[static_cast<std::size_t>(v)] = 1;
    for (int k = rings.offsets[v]; k < rings.offsets[v + 1]; ++k) turns[static_cast<std::size_t>(at(rings.neighbors, k))] = 1;
  }
  Rotations rotation(static_cast<std::size_t>(vertex_count), Eigen::Matrix3d::Identity());
  std::vector<int> frontier;
  for (int v = 0; v < vertex_count; ++v) {
    if (!at(turns, v) || at(stretch, v) > 1) continue;
    bool clean = true;
    for (int k = rings.offsets[v]; k < rings.offsets[v + 1] && clean; ++k) clean = at(stretch, at(rings.neighbors, k)) == 1;
    if (!clean) continue;
    rotation[static_cast<std::size_t>(v)] = ring_rotation(rest, posed, rings, v);
    known[static_cast<std::size_t>(v)] = 1;
    frontier.push_back(v);
  }
  for (std::size_t next = 0; next < frontier.size(); ++next) {
    const int v = frontier[next];
    for (int k = rings.offsets[v]; k < rings.offsets[v + 1]; ++k) {
      const int u = at(rings.neighbors, k);
      if (!at(turns, u) || at(known, u)) continue;
      rotation[static_cast<std::size_t>(u)] = rotation[static_cast<std::size_t>(v)];
      known[static_cast<std::size_t>(u)] = 1;
      frontier.push_back(u);
    }
  }
  Eigen::MatrixX3d rhs(n, 3);
  for (int step = 0; step <= iterations; ++step) {
    if (step > 0) {
      for (int v = 0; v < vertex_count; ++v) {
        if (at(turns, v)) rotation[static_cast<std::size_t>(v)] = ring_rotation(rest, posed, rings, v);
      }
    }
    rhs.setZero();
    for (Eigen::Index i = 0; i < n; ++i) {
      const int v = patch[static_cast<std::size_t>(i)];
      for (int k = rings.offsets[v]; k < rings.offsets[v + 1]; ++k) {
        const int u = at(rings.neighbors, k);
        const Eigen::Vector3d edge = (rest.row(v) - rest.row(u)).cast<double>().transpose();
        rhs.row(i) += (0.5 * (at(rotation, v) + at(rotation, u)) * edge).transpose();
        if (at(unknown, u) < 0) rhs.row(i) += posed.row(u).cast<double>();
      }
    }
    const Eigen::MatrixX3d solved = solver.solve(rhs);
    for (Eigen::Index i = 0; i < n; ++i) posed.row(patch[static_cast<std::size_t>(i)]) = solved.row(i).cast<float>();
  }
}

/// The patch's connected pieces (through edges between patch vertices), as rows of `patch`.
std::vector<std::vector<int>> patch_pieces(const VertexRings& rings, const std::vector<int>& patch, const std::vector<int>& unknown) {
  std::vector<std::vector<int>> pieces;
  std::vector<char> seen(patch.size(), 0);
  for (std::size_t first = 0; first < patch.size(); ++first) {
    if (seen[first]) continue;
    std::vector<int> piece{static_cast<int>(first)};
    seen[first] = 1;
    for (std::size_t next = 0; next < piece.size(); ++next) {
      const int v = patch[static_cast<std::size_t>(piece[next])];
      for (int k = rings.offsets[v]; k < rings.offsets[v + 1]; ++k) {
        const int j = unknown[static_cast<std::size_t>(rings.neighbors[static_cast<std::size_t>(k)])];
        if (j >= 0 && !seen[static_cast<std::size_t>(j)]) seen[static_cast<std::size_t>(j)] = 1, piece.push_back(j);
      }
    }
    pieces.push_back(std::move(piece));
  }
  return pieces;
}

}  // namespace

TearRepairTopology tear_repair_topology(const Mesh& rest) {
  return {unique_edges(rest.triangles), vertex_rings(rest.vertex_count(), rest.triangles), connected_components(rest.vertex_count(), rest.triangles)};
}

TearRepair repair_tears(const Mesh& rest, Vertices& posed, const TearRepairOptions& options) {
  return repair_tears(rest, tear_repair_topology(rest), posed, options);
}

TearRepair repair_tears(const Mesh& rest, const TearRepairTopology& topology, Vertices& posed, const TearRepairOptions& options) {
  TearRepair report;
  const auto vertex_count = static_cast<int>(rest.vertex_count());
  const std::vector<double> stretch = stretch_at_vertices(rest, topology.edges, posed, options, report);
  if (report.stretched_edges == 0) return report;
  const VertexRings& rings = topology.rings;
  std::vector<char> in_patch(static_cast<std::size_t>(vertex_count), 0);
  for (int v = 0; v < vertex_count; ++v) in_patch[static_cast<std::size_t>(v)] = stretch[static_cast<std::size_t>(v)] > 1 ? 1 : 0;
  for (int ring = 0; ring < options.rings; ++ring) {
    std::vector<char> grown = in_patch;
    for (int v = 0; v < vertex_count; ++v) {
      if (!in_patch[static_cast<std::size_t>(v)]) continue;
      for (int k = rings.offsets[v]; k < rings.offsets[v + 1]; ++k) grown[static_cast<std::size_t>(rings.neighbors[static_cast<std::size_t>(k)])] = 1;
    }
    in_patch = std::move(grown);
  }
  // Separate parts with a vertex outside the patch are held by it; the others turn rigidly.
  const Components& parts = topology.parts;
  std::vector<char> held(static_cast<std::size_t>(parts.count), 0);
  std::vector<std::vector<int>> loose(static_cast<std::size_t>(parts.count));
  for (int v = 0; v < vertex_count; ++v) {
    const auto part = static_cast<std::size_t>(parts.labels[static_cast<std::size_t>(v)]);
    if (!in_patch[static_cast<std::size_t>(v)] && rings.degree(v) > 0) held[part] = 1;
    if (in_patch[static_cast<std::size_t>(v)]) loose[part].push_back(v);
  }
  std::vector<int> unknown(static_cast<std::size_t>(vertex_count), -1);
  std::vector<int> patch;
  for (std::size_t part = 0; part < loose.size(); ++part) {
    if (loose[part].empty()) continue;
    if (held[part]) {
      for (const int v : loose[part]) unknown[static_cast<std::size_t>(v)] = static_cast<int>(patch.size()), patch.push_back(v);
      continue;
    }
    double worst = 1;
    for (const int v : loose[part]) worst = std::max(worst, stretch[static_cast<std::size_t>(v)]);
    if (loose[part].size() >= 3) make_rigid(rest.vertices, posed, loose[part], mend_share(worst, options)), ++report.rigid_parts;
  }
  report.patch_vertices = static_cast<int>(patch.size());
  if (patch.empty()) return report;
  Vertices skinned(static_cast<Eigen::Index>(patch.size()), 3);
  for (std::size_t i = 0; i < patch.size(); ++i) skinned.row(static_cast<Eigen::Index>(i)) = posed.row(patch[i]);
  solve_patch(rest.vertices, posed, rings, patch, unknown, stretch, options.iterations);
  // Each connected piece of the patch mended by as much as its worst edge asks.
  for (const std::vector<int>& piece : patch_pieces(rings, patch, unknown)) {
    double worst = 1;
    for (const int i : piece) worst = std::max(worst, stretch[static_cast<std::size_t>(patch[static_cast<std::size_t>(i)])]);
    const float share = mend_share(worst, options);
    for (const int i : piece) {
      const int v = patch[static_cast<std::size_t>(i)];
      posed.row(v) = skinned.row(i) + share * (posed.row(v) - skinned.row(i));
    }
  }
  return report;
}

}  // namespace skinpose
