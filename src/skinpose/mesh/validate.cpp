#include "skinpose/mesh/validate.h"

#include <cmath>

#include <fmt/format.h>

#include "skinpose/util/error.h"

namespace skinpose {

void check_vertex_count(long long count, const std::string& source) {
  if (count > kMaxVertexCount) {
    throw InvalidInputError(fmt::format("{}: {} vertices is more than the limit of {}", source,
                                        count, kMaxVertexCount));
  }
}

namespace {

void validate_skin(const Skin& skin, int vertex_count, const std::string& source) {
  const int joints = skin.joint_count();
  if (static_cast<int>(skin.joint_parents.size()) != joints ||
      static_cast<int>(skin.inverse_bind_matrices.size()) != joints) {
    throw InvalidInputError(fmt::format(
        "{}: skin has {} joint names but {} parents and {} inverse bind matrices", source, joints,
        skin.joint_parents.size(), skin.inverse_bind_matrices.size()));
  }
  for (int j = 0; j < joints; ++j) {
    const int parent = skin.joint_parents[j];
    if (parent < -1 || parent >= joints || parent == j) {
      throw InvalidInputError(fmt::format("{}: joint '{}' has invalid parent index {}", source,
                                          skin.joint_names[j], parent));
    }
    if (!skin.inverse_bind_matrices[j].allFinite()) {
      throw InvalidInputError(fmt::format("{}: joint '{}' has a non-finite inverse bind matrix (a joint scaled to zero?)", source, skin.joint_names[j]));
    }
  }
  if (skin.vertex_joints.rows() != vertex_count || skin.vertex_weights.rows() != vertex_count ||
      skin.vertex_joints.cols() != skin.vertex_weights.cols()) {
    throw InvalidInputError(fmt::format(
        "{}: skin influences are [{},{}] joints and [{},{}] weights for {} vertices", source,
        skin.vertex_joints.rows(), skin.vertex_joints.cols(), skin.vertex_weights.rows(),
        skin.vertex_weights.cols(), vertex_count));
  }
  for (Eigen::Index v = 0; v < skin.vertex_joints.rows(); ++v) {
    for (Eigen::Index k = 0; k < skin.vertex_joints.cols(); ++k) {
      const float weight = skin.vertex_weights(v, k);
      const int joint = skin.vertex_joints(v, k);
      if (!std::isfinite(weight) || weight < 0.0f) {
        throw InvalidInputError(
            fmt::format("{}: vertex {} has skin weight {} (expected finite, >= 0)", source, v, weight));
      }
      if (weight > 0.0f && (joint < 0 || joint >= joints)) {
        throw InvalidInputError(fmt::format(
            "{}: vertex {} is weighted to joint {}, but the skin has {} joints", source, v, joint, joints));
      }
    }
  }
}

}  // namespace

std::string objects_problem(const std::vector<MeshObject>& objects, int vertex_count, const Triangles& triangles) {
  long long next_vertex = 0, next_triangle = 0;  // summed as read: no overflow on a wild count
  for (const MeshObject& object : objects) {
    if (object.first_vertex != next_vertex || object.first_triangle != next_triangle || object.vertex_count < 0 || object.triangle_count < 0) {
      return fmt::format("object '{}' does not follow the one before it", object.name);
    }
    next_vertex += object.vertex_count;
    next_triangle += object.triangle_count;
    if (next_vertex > vertex_count || next_triangle > triangles.rows()) {
      return fmt::format("object '{}' reaches past the mesh's {} vertices and {} triangles", object.name, vertex_count, triangles.rows());
    }
    const auto own = triangles.middleRows(object.first_triangle, object.triangle_count).array();
    if ((own < object.first_vertex).any() || (own >= next_vertex).any()) return fmt::format("object '{}' has a triangle on another object's vertices", object.name);
  }
  if (!objects.empty() && (next_vertex != vertex_count || next_triangle != triangles.rows())) {
    return fmt::format("the objects hold {} of {} vertices and {} of {} triangles", next_vertex, vertex_count, next_triangle, triangles.rows());
  }
  return {};
}

void validate_mesh(const Mesh& mesh, const std::string& source) {
  const int vertex_count = mesh.vertex_count();
  if (vertex_count == 0) throw InvalidInputError(fmt::format("{}: mesh has no vertices", source));
  check_vertex_count(vertex_count, source);
  for (int v = 0; v < vertex_count; ++v) {
    if (!mesh.vertices.row(v).allFinite()) {
      throw InvalidInputError(fmt::format("{}: vertex {} has a non-finite coordinate ({}, {}, {})",
                                          source, v, mesh.vertices(v, 0), mesh.vertices(v, 1),
                                          mesh.vertices(v, 2)));
    }
  }
  for (int f = 0; f < mesh.triangle_count(); ++f) {
    for (int c = 0; c < 3; ++c) {
      const int index = mesh.triangles(f, c);
      if (index < 0 || index >= vertex_count) {
        throw InvalidInputError(fmt::format(
            "{}: triangle {} references vertex {}, but the mesh has {} vertices", source, f, index,
            vertex_count));
      }
    }
  }
  if (mesh.triangle_texcoords.rows() != 0) {
    if (mesh.triangle_texcoords.rows() != mesh.triangles.rows()) {
      throw InvalidInputError(fmt::format("{}: {} texcoord triangles for {} triangles", source,
                                          mesh.triangle_texcoords.rows(), mesh.triangles.rows()));
    }
    if ((mesh.triangle_texcoords.array() >= mesh.texcoords.rows()).any() ||
        (mesh.triangle_texcoords.array() < -1).any()) {
      throw InvalidInputError(fmt::format("{}: texcoord index out of range ({} texcoords)", source,
                                          mesh.texcoords.rows()));
    }
  }
  if (mesh.skin) validate_skin(*mesh.skin, vertex_count, source);
  if (const std::string problem = objects_problem(mesh.objects, mesh.vertex_count(), mesh.triangles); !problem.empty()) throw InvalidInputError(fmt::format("{}: {}", source, problem));
}

}  // namespace skinpose
