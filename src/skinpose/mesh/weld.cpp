#include "skinpose/mesh/weld.h"

#include <cmath>
#include <cstring>
#include <unordered_map>

#include "skinpose/mesh/geometry.h"

namespace skinpose {

namespace {

struct CellHash {
  std::size_t operator()(const Eigen::Vector3i& cell) const {
    return (static_cast<std::size_t>(cell.x()) * 73856093u) ^ (static_cast<std::size_t>(cell.y()) * 19349663u) ^
           (static_cast<std::size_t>(cell.z()) * 83492791u);
  }
};
struct CellEqual {
  bool operator()(const Eigen::Vector3i& a, const Eigen::Vector3i& b) const { return a == b; }
};

/// The position's exact bits, with −0 read as +0 (they compare equal).
Eigen::Vector3i exact_key(const Eigen::RowVector3f& p) {
  Eigen::Vector3i key;
  for (int a = 0; a < 3; ++a) {
    const float value = p[a] == 0.0f ? 0.0f : p[a];
    std::memcpy(&key[a], &value, sizeof(float));
  }
  return key;
}

}  // namespace

WeldedMesh weld_vertices(const Mesh& mesh, float tolerance) {
  const int vertex_count = mesh.vertex_count();
  WeldedMesh result;
  result.original_to_welded.assign(static_cast<std::size_t>(vertex_count), -1);
  std::vector<std::int32_t> kept;  // original index of each welded vertex

  if (tolerance <= 0.0f) {
    // Identical positions only: one hash lookup per vertex.
    std::unordered_map<Eigen::Vector3i, std::int32_t, CellHash, CellEqual> first;
    first.reserve(static_cast<std::size_t>(vertex_count));
    for (int v = 0; v < vertex_count; ++v) {
      const auto [found, inserted] = first.try_emplace(exact_key(mesh.vertices.row(v)), static_cast<std::int32_t>(kept.size()));
      if (inserted) kept.push_back(v);
      result.original_to_welded[static_cast<std::size_t>(v)] = found->second;
    }
  }
  // Hash grid with cells of size `tolerance`: a match lies in one of the 27 cells around.
  const float cell_size = tolerance > 0.0f ? tolerance : 1.0f;
  const Eigen::Vector3f origin = vertex_count > 0 ? bounding_box(mesh.vertices).lower : Eigen::Vector3f::Zero();
  std::unordered_map<Eigen::Vector3i, std::vector<std::int32_t>, CellHash, CellEqual> grid;
  auto cell_of = [&](int v) {
    const Eigen::Vector3f scaled = (mesh.vertices.row(v).transpose() - origin) / cell_size;
    return Eigen::Vector3i(static_cast<int>(std::floor(scaled.x())), static_cast<int>(std::floor(scaled.y())),
                           static_cast<int>(std::floor(scaled.z())));
  };
  for (int v = 0; v < vertex_count && tolerance > 0.0f; ++v) {
    const Eigen::Vector3i cell = cell_of(v);
    int match = -1;
    for (int dx = -1; dx <= 1 && match < 0; ++dx) {
      for (int dy = -1; dy <= 1 && match < 0; ++dy) {
        for (int dz = -1; dz <= 1 && match < 0; ++dz) {
          const auto found = grid.find(cell + Eigen::Vector3i(dx, dy, dz));
          if (found == grid.end()) continue;
          for (const std::int32_t candidate : found->second) {
            if ((mesh.vertices.row(kept[candidate]) - mesh.vertices.row(v)).norm() <= tolerance) {
              match = candidate;
              break;
            }
          }
        }
      }
    }
    if (match < 0) {
      match = static_cast<int>(kept.size());
      kept.push_back(v);
      grid[cell].push_back(match);
    }
    result.original_to_welded[v] = match;
  }

  Mesh& welded = result.mesh;
  welded.vertices.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (std::size_t w = 0; w < kept.size(); ++w) welded.vertices.row(static_cast<Eigen::Index>(w)) = mesh.vertices.row(kept[w]);
  welded.triangles = mesh.triangles;
  for (Eigen::Index i = 0; i < welded.triangles.size(); ++i) {
    welded.triangles.data()[i] = result.original_to_welded[mesh.triangles.data()[i]];
  }
  welded.texcoords = mesh.texcoords;
  welded.triangle_texcoords = mesh.triangle_texcoords;
  welded.format_y_up_z_front = mesh.format_y_up_z_front;
  if (mesh.skin) {
    Skin skin = *mesh.skin;
    skin.vertex_joints.resize(static_cast<Eigen::Index>(kept.size()), mesh.skin->vertex_joints.cols());
    skin.vertex_weights.resize(static_cast<Eigen::Index>(kept.size()), mesh.skin->vertex_weights.cols());
    for (std::size_t w = 0; w < kept.size(); ++w) {
      skin.vertex_joints.row(static_cast<Eigen::Index>(w)) = mesh.skin->vertex_joints.row(kept[w]);
      skin.vertex_weights.row(static_cast<Eigen::Index>(w)) = mesh.skin->vertex_weights.row(kept[w]);
    }
    welded.skin = std::move(skin);
  }
  return result;
}

Vertices unweld(const Vertices& welded, const std::vector<std::int32_t>& original_to_welded) {
  Vertices original(static_cast<Eigen::Index>(original_to_welded.size()), 3);
  for (std::size_t v = 0; v < original_to_welded.size(); ++v) {
    original.row(static_cast<Eigen::Index>(v)) = welded.row(original_to_welded[v]);
  }
  return original;
}

Rig unweld(const Rig& welded, const std::vector<std::int32_t>& original_to_welded) {
  Rig original = welded;
  const auto rows = static_cast<Eigen::Index>(original_to_welded.size());
  original.vertex_joints.resize(rows, welded.vertex_joints.cols());
  original.vertex_weights.resize(rows, welded.vertex_weights.cols());
  for (Eigen::Index v = 0; v < rows; ++v) {
    original.vertex_joints.row(v) = welded.vertex_joints.row(original_to_welded[static_cast<std::size_t>(v)]);
    original.vertex_weights.row(v) = welded.vertex_weights.row(original_to_welded[static_cast<std::size_t>(v)]);
  }
  return original;
}

}  // namespace skinpose
