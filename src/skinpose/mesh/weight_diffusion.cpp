#include "skinpose/mesh/weight_diffusion.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <fmt/format.h>

#include "skinpose/mesh/topology.h"
#include "skinpose/util/error.h"

namespace skinpose {

VertexValues diffuse_vertex_values(const VertexValues& values, const Triangles& triangles, float lambda) {
  if (lambda < 0.0f) throw InvalidInputError(fmt::format("weight diffusion: λ must be at least 0, got {}", lambda));
  if (lambda == 0.0f || values.rows() == 0) return values;
  const auto vertices = values.rows();
  if (triangles.size() > 0 && triangles.maxCoeff() >= vertices) throw InvalidInputError("weight diffusion: a triangle indexes past the values");
  const Edges edges = unique_edges(triangles);
  Eigen::VectorXd degree = Eigen::VectorXd::Zero(vertices);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(4 * edges.rows() + vertices));
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    const int a = edges(e, 0), b = edges(e, 1);
    degree[a] += 1.0, degree[b] += 1.0;
    entries.emplace_back(a, b, -lambda);
    entries.emplace_back(b, a, -lambda);
  }
  // The mass of a vertex is its degree; an isolated one gets mass 1 and no Laplacian term,
  // so its row is the identity.
  Eigen::VectorXd mass = degree.cwiseMax(1.0);
  for (Eigen::Index v = 0; v < vertices; ++v) entries.emplace_back(v, v, mass[v] + lambda * degree[v]);
  Eigen::SparseMatrix<double> system(vertices, vertices);
  system.setFromTriplets(entries.begin(), entries.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(system);
  if (solver.info() != Eigen::Success) throw InvalidInputError("weight diffusion: the system could not be factorised");
  const Eigen::MatrixXd right = mass.asDiagonal() * values.cast<double>();
  return solver.solve(right).cast<float>();
}

}  // namespace skinpose
