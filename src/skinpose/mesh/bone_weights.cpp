#include "skinpose/mesh/bone_weights.h"

#include <algorithm>
#include <numeric>
#include <queue>

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <fmt/format.h>

#include "skinpose/mesh/topology.h"
#include "skinpose/util/error.h"

namespace skinpose {

namespace {

constexpr double kCotangentLimit = 1e3;   ///< needle triangles: a bounded conductance keeps the system well conditioned
constexpr double kGeodesicWidth = 0.75;   ///< Gaussian width of the geodesic falloff, in local thicknesses

void require_input(const Mesh& mesh, const std::vector<Bone>& bones, int influences) {
  if (mesh.vertex_count() == 0 || mesh.triangles.rows() == 0) throw InvalidInputError("bone weights: the mesh is empty");
  if (bones.empty()) throw InvalidInputError("bone weights: no bones");
  if (influences < 1) throw InvalidInputError("bone weights: influences must be at least 1");
}

/// Each vertex's nearest bone and its distance [V].
void nearest_bones(const Vertices& vertices, const std::vector<Bone>& bones, std::vector<int>& nearest, std::vector<float>& distance) {
  const auto count = static_cast<std::size_t>(vertices.rows());
  nearest.assign(count, 0);
  distance.assign(count, std::numeric_limits<float>::infinity());
  for (std::size_t v = 0; v < count; ++v) {
    const Eigen::Vector3f point = vertices.row(static_cast<Eigen::Index>(v)).transpose();
    for (std::size_t b = 0; b < bones.size(); ++b) {
      const float d = distance_to_bone(point, bones[b]);
      if (d < distance[v]) distance[v] = d, nearest[v] = static_cast<int>(b);
    }
  }
}

/// The `influences` largest entries of each row of dense [V,B], renormalised.
BoneWeights top_weights(const Eigen::MatrixXd& dense, const std::vector<int>& fallback, int influences) {
  const Eigen::Index vertices = dense.rows(), bones = dense.cols();
  const int k = static_cast<int>(std::min<Eigen::Index>(influences, bones));
  BoneWeights out{JointIndices::Zero(vertices, influences), JointWeights::Zero(vertices, influences)};
  std::vector<int> order(static_cast<std::size_t>(bones));
  for (Eigen::Index v = 0; v < vertices; ++v) {
    std::iota(order.begin(), order.end(), 0);
    std::partial_sort(order.begin(), order.begin() + k, order.end(),
                      [&](int a, int b) { return dense(v, a) > dense(v, b) || (dense(v, a) == dense(v, b) && a < b); });
    double sum = 0.0;
    for (int s = 0; s < k; ++s) sum += std::max(0.0, dense(v, order[static_cast<std::size_t>(s)]));
    if (!(sum > 0.0)) {  // nothing reached it: the nearest bone takes it whole
      out.joints(v, 0) = fallback[static_cast<std::size_t>(v)];
      out.weights(v, 0) = 1.0f;
      continue;
    }
    for (int s = 0; s < k; ++s) {
      const double w = std::max(0.0, dense(v, order[static_cast<std::size_t>(s)])) / sum;
      out.weights(v, s) = static_cast<float>(w);
      out.joints(v, s) = w > 0.0 ? order[static_cast<std::size_t>(s)] : 0;
    }
  }
  return out;
}

}  // namespace

float distance_to_bone(const Eigen::Vector3f& point, const Bone& bone) {
  const Eigen::Vector3f axis = bone.end - bone.start;
  const float length2 = axis.squaredNorm();
  const float t = length2 > 0.0f ? std::clamp((point - bone.start).dot(axis) / length2, 0.0f, 1.0f) : 0.0f;
  return (point - (bone.start + t * axis)).norm();
}

BoneWeights heat_bone_weights(const Mesh& mesh, const std::vector<Bone>& bones, int influences) {
  require_input(mesh, bones, influences);
  const auto count = static_cast<Eigen::Index>(mesh.vertex_count());
  std::vector<int> nearest;
  std::vector<float> distance;
  nearest_bones(mesh.vertices, bones, nearest, distance);

  // L + M H, assembled from cotangent weights and a third of each triangle's area per corner.
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd area = Eigen::VectorXd::Zero(count);
  for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f) {
    for (int corner = 0; corner < 3; ++corner) {
      const int i = mesh.triangles(f, corner), j = mesh.triangles(f, (corner + 1) % 3), o = mesh.triangles(f, (corner + 2) % 3);
      const Eigen::Vector3d a = (mesh.vertices.row(i) - mesh.vertices.row(o)).transpose().cast<double>();
      const Eigen::Vector3d b = (mesh.vertices.row(j) - mesh.vertices.row(o)).transpose().cast<double>();
      const double sine = a.cross(b).norm();
      if (corner == 0) {
        const double third = sine / 6.0;  // the triangle's area is half the cross product
        for (int c = 0; c < 3; ++c) area[mesh.triangles(f, c)] += third;
      }
      if (!(sine > 0.0)) continue;
      const double w = std::clamp(0.5 * a.dot(b) / sine, 0.0, kCotangentLimit);  // half the cotangent at o, for edge i–j
      entries.emplace_back(i, j, -w);
      entries.emplace_back(j, i, -w);
      entries.emplace_back(i, i, w);
      entries.emplace_back(j, j, w);
    }
  }
  Eigen::VectorXd heat(count);
  for (Eigen::Index v = 0; v < count; ++v) {
    const double d = std::max(1e-6, static_cast<double>(distance[static_cast<std::size_t>(v)]));
    heat[v] = std::max(area[v], 1e-12) / (d * d);
    entries.emplace_back(v, v, heat[v]);
  }
  Eigen::SparseMatrix<double> system(count, count);
  system.setFromTriplets(entries.begin(), entries.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(system);
  if (solver.info() != Eigen::Success) throw InvalidInputError("bone weights: the heat system could not be factored");

  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(count, static_cast<Eigen::Index>(bones.size()));
  for (Eigen::Index v = 0; v < count; ++v) rhs(v, nearest[static_cast<std::size_t>(v)]) = heat[v];
  const Eigen::MatrixXd dense = solver.solve(rhs);
  return top_weights(dense, nearest, influences);
}

BoneWeights geodesic_bone_weights(const Mesh& mesh, const std::vector<Bone>& bones, int influences) {
  require_input(mesh, bones, influences);
  const int count = mesh.vertex_count();
  std::vector<int> nearest;
  std::vector<float> thickness;
  nearest_bones(mesh.vertices, bones, nearest, thickness);
  const VertexRings rings = vertex_rings(count, mesh.triangles);

  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(count, static_cast<Eigen::Index>(bones.size()));
  std::vector<double> geodesic(static_cast<std::size_t>(count));
  using Entry = std::pair<double, int>;
  for (std::size_t b = 0; b < bones.size(); ++b) {
    std::fill(geodesic.begin(), geodesic.end(), std::numeric_limits<double>::infinity());
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
    for (int v = 0; v < count; ++v) {
      if (nearest[static_cast<std::size_t>(v)] == static_cast<int>(b)) geodesic[static_cast<std::size_t>(v)] = 0.0, queue.emplace(0.0, v);
    }
    while (!queue.empty()) {
      const auto [d, v] = queue.top();
      queue.pop();
      if (d > geodesic[static_cast<std::size_t>(v)]) continue;
      for (int n = rings.offsets[static_cast<std::size_t>(v)]; n < rings.offsets[static_cast<std::size_t>(v) + 1]; ++n) {
        const int u = rings.neighbors[static_cast<std::size_t>(n)];
        const double next = d + (mesh.vertices.row(u) - mesh.vertices.row(v)).norm();
        if (next < geodesic[static_cast<std::size_t>(u)]) geodesic[static_cast<std::size_t>(u)] = next, queue.emplace(next, u);
      }
    }
    for (int v = 0; v < count; ++v) {
      const double width = kGeodesicWidth * std::max(1e-6f, thickness[static_cast<std::size_t>(v)]);
      const double x = geodesic[static_cast<std::size_t>(v)] / width;
      dense(v, static_cast<Eigen::Index>(b)) = std::isfinite(x) ? std::exp(-x * x) : 0.0;
    }
  }
  return top_weights(dense, nearest, influences);
}

}  // namespace skinpose
