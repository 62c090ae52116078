#include "skinpose/eval/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include <fmt/format.h>

#include "skinpose/mesh/geometry.h"
#include "skinpose/mesh/point_grid.h"
#include "skinpose/mesh/topology.h"
#include "skinpose/util/error.h"

namespace skinpose {

namespace {

void require_same_shape(const Vertices& predicted, const Vertices& truth, const char* metric) {
  if (predicted.rows() != truth.rows() || predicted.rows() == 0) {
    throw InvalidInputError(fmt::format("{}: prediction has {} vertices, truth {}", metric, predicted.rows(), truth.rows()));
  }
}

/// Mean over `from` of the squared distance to the nearest point of `to`.
double mean_nearest_squared(const Vertices& from, const Vertices& to) {
  const PointGrid grid(to);
  double sum = 0;
  for (Eigen::Index i = 0; i < from.rows(); ++i) sum += grid.nearest(from.row(i)).squared;
  return sum / static_cast<double>(from.rows());
}

}  // namespace

Vertices bbox_centred(const Vertices& vertices) {
  const Eigen::Vector3f centre = bounding_box(vertices).center();
  return vertices.rowwise() - centre.transpose();
}

double point_mean_squared_distance(const Vertices& predicted, const Vertices& truth) {
  require_same_shape(predicted, truth, "PMD");
  const Vertices difference = bbox_centred(predicted) - bbox_centred(truth);
  return difference.cast<double>().squaredNorm() / (3.0 * static_cast<double>(predicted.rows()));
}

double edge_length_error(const Vertices& predicted, const Vertices& truth, const Triangles& triangles) {
  require_same_shape(predicted, truth, "EL");
  const Edges edges = unique_edges(triangles);
  if (edges.rows() == 0) return 0.0;
  double sum = 0;
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    const double a = (predicted.row(edges(e, 0)) - predicted.row(edges(e, 1))).norm();
    const double b = (truth.row(edges(e, 0)) - truth.row(edges(e, 1))).norm();
    sum += (a - b) * (a - b);
  }
  return sum / static_cast<double>(edges.rows());
}

double torn_edge_fraction(const Vertices& predicted, const Vertices& truth, const Triangles& triangles, double ratio) {
  require_same_shape(predicted, truth, "torn edges");
  const Edges edges = unique_edges(triangles);
  if (edges.rows() == 0) return 0.0;
  long long torn = 0;
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    const double a = (predicted.row(edges(e, 0)) - predicted.row(edges(e, 1))).norm();
    const double b = (truth.row(edges(e, 0)) - truth.row(edges(e, 1))).norm();
    torn += a > ratio * b || b > ratio * a;
  }
  return static_cast<double>(torn) / static_cast<double>(edges.rows());
}

double chamfer_distance(const Vertices& predicted, const Vertices& truth) {
  if (predicted.rows() == 0 || truth.rows() == 0) throw InvalidInputError("CD: empty point set");
  const Vertices p = bbox_centred(predicted), g = bbox_centred(truth);
  return mean_nearest_squared(p, g) + mean_nearest_squared(g, p);
}

double max_vertex_distance(const Vertices& predicted, const Vertices& truth) {
  require_same_shape(predicted, truth, "MaxDist");
  return (bbox_centred(predicted) - bbox_centred(truth)).rowwise().norm().maxCoeff();
}

double mean_joint_error(const JointPositions& predicted, const JointPositions& truth) {
  if (predicted.rows() != truth.rows() || predicted.rows() == 0) {
    throw InvalidInputError(fmt::format("joint error: {} predicted joints, {} true", predicted.rows(), truth.rows()));
  }
  return (predicted - truth).rowwise().norm().mean();
}

double skinning_weight_l1(const Rig& predicted, const Rig& truth) {
  if (predicted.vertex_count() != truth.vertex_count() || predicted.joint_count() != truth.joint_count() || truth.vertex_count() == 0) {
    throw InvalidInputError(fmt::format("weight error: rigs of {} and {} vertices", predicted.vertex_count(), truth.vertex_count()));
  }
  const int joints = truth.joint_count();
  double sum = 0;
  std::vector<float> difference(static_cast<std::size_t>(joints));
  for (int v = 0; v < truth.vertex_count(); ++v) {
    std::fill(difference.begin(), difference.end(), 0.0f);
    for (Eigen::Index k = 0; k < predicted.vertex_weights.cols(); ++k) difference[static_cast<std::size_t>(predicted.vertex_joints(v, k))] += predicted.vertex_weights(v, k);
    for (Eigen::Index k = 0; k < truth.vertex_weights.cols(); ++k) difference[static_cast<std::size_t>(truth.vertex_joints(v, k))] -= truth.vertex_weights(v, k);
    for (const float d : difference) sum += std::abs(d);
  }
  return sum / truth.vertex_count();
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t half = values.size() / 2;
  return values.size() % 2 ? values[half] : 0.5 * (values[half - 1] + values[half]);
}

}  // namespace skinpose
